#pragma once
// The `initial_conditions` case: any problem from an HDF5 file in the SWIFT/GADGET IC layout
// (io/initial_conditions.hpp), in 1, 2 or 3 dimensions, in a periodic box or open.
#include <filesystem>

#include "cases/registry.hpp"
#include "io/limits.hpp"
#include "io/params.hpp"

namespace rsph {

const io::Schema& initial_conditions_schema();
// The file the case reads: key `file`, a relative path taken from the case file's folder.
std::filesystem::path initial_conditions_file(const io::Params& p);
// Reads the file's header (count and dimension); ParamError naming the key or the file.
io::RunEstimate initial_conditions_estimate(const io::Params& p);
// Reads and checks the whole file (one-line ParamError naming file and dataset, before any
// output), then runs it.
CaseOutcome run_initial_conditions(const io::Params& p, const RunOptions& opt);

}  // namespace rsph
