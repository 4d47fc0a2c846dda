#pragma once
// Shared by the validation tests: run a case file of cases/ with overrides, no files written.
#include <string>
#include <vector>

#include "cases/shock_tube_case.hpp"
#include "cases/shock_tube_run.hpp"
#include "io/params.hpp"

namespace rsph::test {

inline io::Params case_params(const std::string& name, const std::vector<std::string>& sets) {
    return io::load_params(std::string(RSPH_SOURCE_DIR) + "/cases/" + name, sets,
                           [](const std::string&, const std::string&) -> const io::Schema& { return shock_tube_schema(); });
}

inline ShockTubeResult run_case(const std::string& name, const std::vector<std::string>& sets) {
    return run_shock_tube(case_params(name, sets), ShockTubeOptions{});
}

}  // namespace rsph::test
