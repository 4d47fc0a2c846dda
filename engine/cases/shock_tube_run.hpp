#pragma once
// Running a shock_tube case end to end: set-up, the time loop, snapshots, the exact profile,
// L1 errors and summary.json.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "cases/conserved.hpp"
#include "cases/shock_tube.hpp"
#include "graph/step_context.hpp"
#include "io/params.hpp"
#include "io/progress.hpp"
#include "io/run_options.hpp"

namespace rsph {

struct ShockTubeResult {
    ShockTubeSetup setup;
    L1Errors l1;
    ConservedTotals start, end;
    std::uint64_t steps = 0;
    double time = 0.0;
    double wall_seconds = 0.0;
    Particles<1> final_state;
    StageTimers timers;
    DensityDiagnostics density;
    std::string failure;  // empty on success
};

using ShockTubeOptions = RunOptions;

// Throws io::ParamError for inconsistent keys (before any output is written). A run that turns
// non-physical returns with `failure` set, its last good snapshot on disk.
ShockTubeResult run_shock_tube(const io::Params& params, const ShockTubeOptions& opt);

}  // namespace rsph
