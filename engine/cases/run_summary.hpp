#pragma once
// The part of summary.json every case shares: what ran, how it ended, how long it took.
#include <string>

#include <nlohmann/json.hpp>

#include "graph/step_context.hpp"
#include "io/build_id.hpp"
#include "io/params.hpp"

namespace rsph {

struct RunRecord {
    std::string case_name;
    std::string failure;  // empty: ok
    std::uint64_t steps = 0;
    double time = 0.0, wall_seconds = 0.0;
    int threads = 0;
    const StageTimers* timers = nullptr;
};

inline nlohmann::json run_summary(const io::Params& params, const io::Schema& schema, const RunRecord& r) {
    nlohmann::json j;
    j["case"] = r.case_name;
    j["source"] = params.source;
    j["status"] = r.failure.empty() ? "ok" : "failed";
    if (!r.failure.empty()) j["failure"] = r.failure;
    j["parameters"] = params.to_json(schema);
    j["steps"] = r.steps;
    j["time"] = r.time;
    j["wall_seconds"] = r.wall_seconds;
    j["threads"] = r.threads;
    j["build_id"] = io::build_id();
    if (r.timers) {
        nlohmann::json stages;
        for (int s = 0; s < static_cast<int>(Stage::count); ++s)
            stages[stage_name(static_cast<Stage>(s))] = r.timers->seconds[s];
        j["stage_seconds"] = stages;
        j["neighbour_rebuilds"] = r.timers->neighbour_rebuilds;
    }
    return j;
}

}  // namespace rsph
