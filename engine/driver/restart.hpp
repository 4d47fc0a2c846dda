#pragma once
// What every case's checkpoint carries besides the particles, written and read in one place so that
// all cases continue a run the same way: the state right after the step that reached the
// checkpoint time (time, step, and dt, which the density stage's h extrapolation reads), the
// resolved keys and the output list. A continued run then repeats the uninterrupted one bit for
// bit; only t_end may differ. Each case adds its own counters to the same header. The header also
// names the build that wrote it: continued on another build, the run goes on but says that its
// continuation is not bitwise that of the uninterrupted run.
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/build_id.hpp"
#include "io/checkpoint.hpp"
#include "io/params.hpp"
#include "io/run_output.hpp"

namespace rsph {

template <class Context>
nlohmann::json checkpoint_header(const Context& c, const io::Params& params, const io::Schema& schema,
                                 const io::RunOutput& out) {
    nlohmann::json meta;
    meta["time"] = c.time;
    meta["step"] = c.step;
    meta["dt"] = c.dt;
    meta["parameters"] = params.to_json(schema);
    meta["outputs"] = out.entries_json();
    meta["build_id"] = io::build_id();
    // the stage times and counters so far, so that a continued run's summary covers the whole run
    meta["timers"] = {{"seconds", c.timers.seconds}, {"calls", c.timers.calls},
                      {"neighbour_rebuilds", c.timers.neighbour_rebuilds}};
    return meta;
}

// Loads DIR/checkpoint.bin into ctx and returns its header; throws, naming the file, when the
// checkpoint is unreadable or the case's keys differ from the checkpointed run's.
template <class Context>
nlohmann::json restore_checkpoint(Context& ctx, const std::filesystem::path& dir, const io::Params& params,
                                  const io::Schema& schema) {
    nlohmann::json meta = io::read_checkpoint(dir / "checkpoint.bin", ctx.parts);
    io::require_same_keys_but_t_end(params, schema, meta, dir);
    ctx.time = meta.at("time").get<double>();
    ctx.step = meta.at("step").get<std::uint64_t>();
    ctx.dt = meta.at("dt").get<double>();
    if (meta.contains("timers")) {  // (older checkpoints: the continued run's times only)
        const auto& t = meta.at("timers");
        ctx.timers.seconds = t.at("seconds").get<decltype(ctx.timers.seconds)>();
        ctx.timers.calls = t.at("calls").get<decltype(ctx.timers.calls)>();
        ctx.timers.neighbour_rebuilds = t.at("neighbour_rebuilds").get<std::uint64_t>();
    }
    const std::string written_by = meta.value("build_id", std::string("unknown"));
    if (written_by != io::build_id())
        std::cerr << "rsph: note: " << (dir / "checkpoint.bin").string() << " was written by build " << written_by
                  << ", this is build " << io::build_id()
                  << ": the run continues, but is bitwise an uninterrupted run only on the build that wrote it\n";
    return meta;
}

}  // namespace rsph
