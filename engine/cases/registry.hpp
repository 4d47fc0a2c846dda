#pragma once
// Every case rsph can run, by the name its case files give in `case:`. The command line (run,
// converge, keys, --help) and the tests reach cases only through this list: adding a case is its
// own source file plus one entry in registry.cpp.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/limits.hpp"
#include "io/params.hpp"
#include "io/run_options.hpp"

namespace rsph {

// Errors against a reference solution (eq. 34's L1 norms), for cases that have one.
struct ReferenceErrors {
    double rho = 0, v = 0, p = 0, e = 0;
    std::size_t particles = 0;
};

// What the command line reports of a finished run, whatever the case.
struct CaseOutcome {
    std::string failure;             // empty on success
    std::vector<std::string> lines;  // the run's report on stdout
    std::optional<ReferenceErrors> errors;
    std::uint64_t steps = 0;
    double wall_seconds = 0.0;
};

struct CaseEntry {
    std::string name;
    std::string summary;  // one line for `rsph keys` and the docs
    const io::Schema& (*schema)();
    // The keys' semantic checks and the run's estimate; ParamError naming the key.
    std::function<io::RunEstimate(const io::Params&)> estimate;
    std::function<CaseOutcome(const io::Params&, const RunOptions&)> run;
    // For `rsph converge`: the override that makes level k (0 = the file's resolution) of a case
    // with a reference solution; empty for cases without one.
    std::function<std::string(const io::Params& base, int level)> refine;
};

const std::vector<CaseEntry>& case_registry();
// The case `name` of file `source`; ParamError naming the key 'case' and the known cases.
const CaseEntry& find_case(const std::string& name, const std::string& source);
// For io::load_params: the schema of the file's case.
inline const io::Schema& schema_of_case(const std::string& name, const std::string& source) {
    return find_case(name, source).schema();
}

}  // namespace rsph
