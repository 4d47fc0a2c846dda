#pragma once
// Running a free_jet case: set-up, the time loop with the jet's boundaries, snapshots, the
// jet-front distance at every output time (CSV and summary.json).
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/free_jet.hpp"
#include "graph/step_context.hpp"
#include "io/params.hpp"
#include "io/progress.hpp"
#include "io/run_options.hpp"

namespace rsph {

struct JetFrontSample {
    double time, front, estimate, jet_mass;
    std::size_t particles;
};

struct FreeJetResult {
    FreeJetSetup setup;
    std::vector<JetFrontSample> front;
    std::uint64_t steps = 0, injected = 0, removed = 0;
    std::uint64_t entered = 0;  // ambient gas that came in through the outlets
    std::uint64_t not_refilled = 0;  // of those, entries that left no new ghost (one sat there already)
    std::size_t max_particles = 0;
    double time = 0.0, wall_seconds = 0.0, updates_per_second = 0.0;
    double wall_seconds_before = 0.0;  // of the runs this one continues (--restart), up to their checkpoint
    double inlet_mass_flux = 0.0;  // measured: injected mass / time
    Particles<3> final_state;
    StageTimers timers;
    std::string failure;
};

using FreeJetOptions = RunOptions;

FreeJetResult run_free_jet(const io::Params& params, const FreeJetOptions& opt);

}  // namespace rsph
