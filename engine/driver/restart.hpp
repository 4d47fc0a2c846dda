#pragma once
// What every case's checkpoint carries besides the particles, written and read in one place so that
// all cases continue a run the same way: the state right after the step that reached the
// checkpoint time (time, step, and dt, which the density stage's h extrapolation reads), the
// resolved keys, the output list and the counters as they stood then. A continued run then
// repeats the uninterrupted one bit for bit, its summary's counters included; only t_end may
// differ. Each case adds its own counters to the same header. The header also names the build
// that wrote it: continued on another build, the run goes on but says that its continuation is
// not bitwise that of the uninterrupted run.
//
// --restart DIR reads DIR/checkpoint.bin and, when that one is damaged or missing, the one
// before it, DIR/checkpoint.prev.bin (io/checkpoint.hpp keeps it), with a note naming both and
// why. Every check passes before the run's state or its folder is touched.
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "driver/run_loop.hpp"
#include "io/build_id.hpp"
#include "io/checkpoint.hpp"
#include "io/params.hpp"
#include "io/run_output.hpp"

namespace rsph {

// --restart of a run whose checkpoint is at the t_end asked for: there is nothing left to run,
// and the folder holds the finished run. Not an error (the command line exits 0), so that
// resuming is safe to repeat until done; what() says so in one line.
class RunAlreadyComplete : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

template <class Context>
nlohmann::json checkpoint_header(const Context& c, const CheckpointState<Context>& s, const io::Params& params,
                                 const io::Schema& schema, const io::RunOutput& out) {
    nlohmann::json meta;
    meta["time"] = c.time;
    meta["step"] = c.step;
    meta["dt"] = c.dt;
    meta["parameters"] = params.to_json(schema);
    meta["outputs"] = out.entries_json();
    meta["build_id"] = io::build_id();
    // the stage times and counters so far, so that a continued run's summary covers the whole run
    meta["timers"] = {{"seconds", s.timers.seconds}, {"calls", s.timers.calls},
                      {"neighbour_rebuilds", s.timers.neighbour_rebuilds}};
    const auto& d = s.density_total;
    meta["density_iteration"] = {{"requeried", d.requeried}, {"not_converged", d.not_converged},
                                 {"max_iterations", d.max_iterations_used}, {"evaluations", d.evaluations}};
    return meta;
}

namespace detail {

// Reads and checks the checkpoint `file` of the run in `dir` and, only if all is well, puts its
// state into ctx; returns its output list. read_case(header) reads the case's own fields.
// Throws io::CheckpointError when the file cannot be used (damaged, truncated, not rsph's),
// io::ParamError when it is sound but not one this run can continue (other keys, a time past
// t_end), RunAlreadyComplete when it is at t_end.
template <class Context, class ReadCase>
nlohmann::json restore_from(Context& ctx, const std::filesystem::path& file, const std::filesystem::path& dir,
                            const io::Params& params, const io::Schema& schema, ReadCase& read_case) {
    decltype(ctx.parts) parts;
    io::CheckpointHeader h(file, io::read_checkpoint(file, parts));
    const double time = h.real("time"), dt = h.real("dt");
    const std::uint64_t step = h.count("step");
    // a checkpoint follows a step: time and step are those after it, dt its length
    if (!(time > 0.0) || step == 0)
        h.fail("its time " + io::number_text(time) + " and step " + std::to_string(step) +
               " are not those after a step");
    if (!(dt > 0.0)) h.fail("its time step dt = " + io::number_text(dt) + " is not positive");
    io::require_same_keys_but_t_end(params, schema, h.object("parameters"), dir);
    const double t_end = params.real("t_end");
    if (time > t_end)
        throw io::ParamError(file.string() + ": it is at t = " + io::number_text(time) +
                             ", beyond this run's t_end = " + io::number_text(t_end));
    if (time == t_end)
        throw RunAlreadyComplete(dir.string() + ": the run there already reached t_end = " + io::number_text(t_end) +
                                 " (" + file.filename().string() + "); nothing to do");
    nlohmann::json outputs = h.read("outputs", [&](const nlohmann::json& a) {
        io::RunOutput(dir).restore(a);  // only to check the entries' form
        return a;
    });
    decltype(ctx.timers) timers;
    h.read("timers", [&](const nlohmann::json& t) {
        timers.seconds = t.at("seconds").get<decltype(timers.seconds)>();
        timers.calls = t.at("calls").get<decltype(timers.calls)>();
        timers.neighbour_rebuilds = t.at("neighbour_rebuilds").get<std::uint64_t>();
    });
    decltype(ctx.density_total) density;
    h.read("density_iteration", [&](const nlohmann::json& d) {
        density.requeried = d.at("requeried").get<std::size_t>();
        density.not_converged = d.at("not_converged").get<std::size_t>();
        density.max_iterations_used = d.at("max_iterations").get<int>();
        density.evaluations = d.at("evaluations").get<std::size_t>();
    });
    const std::string written_by = h.string("build_id");
    read_case(h);

    ctx.parts = std::move(parts);
    ctx.time = time;
    ctx.step = step;
    ctx.dt = dt;
    ctx.timers = timers;
    ctx.density_total = density;
    if (written_by != io::build_id())
        std::cerr << "rsph: note: " << file.string() << " was written by build " << written_by << ", this is build "
                  << io::build_id()
                  << ": the run continues, but is bitwise an uninterrupted run only on the build that wrote it\n";
    return outputs;
}

}  // namespace detail

// Loads the checkpoint of the run in `dir` into ctx (see above) and returns its output list;
// read_case(const io::CheckpointHeader&) reads the case's own fields, and must leave the case's
// state whole when it is called again (for the older checkpoint). Throws, naming the file, when
// neither checkpoint can be used or the case's keys differ from the checkpointed run's.
template <class Context, class ReadCase>
nlohmann::json restore_checkpoint(Context& ctx, const std::filesystem::path& dir, const io::Params& params,
                                  const io::Schema& schema, ReadCase&& read_case) {
    const std::filesystem::path newest = dir / "checkpoint.bin", older = io::previous_checkpoint(newest);
    try {
        return detail::restore_from(ctx, newest, dir, params, schema, read_case);
    } catch (const io::CheckpointError& damaged) {
        std::error_code ec;
        if (!std::filesystem::exists(older, ec)) throw;
        try {
            nlohmann::json outputs = detail::restore_from(ctx, older, dir, params, schema, read_case);
            std::cerr << "rsph: note: " << damaged.what() << "; continuing from " << older.string() << " (t = "
                      << io::number_text(ctx.time) << ")\n";
            return outputs;
        } catch (const io::CheckpointError& also) {
            throw io::CheckpointError(newest, damaged.reason() + "; and " + also.what());
        }
    }
}

}  // namespace rsph
