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

struct ShockTubeOptions {
    std::optional<std::filesystem::path> out;  // none: no files (convergence levels, tests)
    Progress::Mode progress = Progress::Mode::off;
    std::uint64_t progress_every = 100;  // steps between plain progress lines when not on a terminal
    int threads = 0;  // only recorded; the caller sets the TBB limit
};

// Throws io::ParamError for inconsistent keys (before any output is written). A run that turns
// non-physical returns with `failure` set, its last good snapshot on disk.
ShockTubeResult run_shock_tube(const io::Params& params, const ShockTubeOptions& opt);

nlohmann::json shock_tube_summary(const io::Params& params, const ShockTubeResult& r, const ShockTubeOptions& opt);

}  // namespace rsph
