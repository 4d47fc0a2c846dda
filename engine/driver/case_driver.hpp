#pragma once
// The one run driver every case goes through: configure the step from the shared keys, let the
// case lay out its particles and attach its boundary layer, continue from a checkpoint
// (--restart) or initialise, open the output folder, run the time loop with snapshots and
// checkpoints, and write the summary; a run that turns non-physical or cannot write stops with
// its failure recorded (summary.json status "failed"), its last good snapshot kept.
//
// A case is a type with
//   using Context = StepContext<D>;            const char* name (its `case:` name);
//   const io::Schema& schema() const;          io::UnitSystem units() const;
//   void set_up(Context&);                     particles, box, boundary hooks (also on --restart)
//   void initialise(Context&);                 a fresh run only, after set_up
//   void save(nlohmann::json& header);         its own counters, into each checkpoint
//   void restore(const io::CheckpointHeader&); and back (may be called twice, see restart.hpp)
//   void on_output(Context&, io::RunOutput*);  optional: at each output time, after the snapshot,
//                                              with every particle (in a distributed run, rank 0
//                                              with them all, gathered; the others with none)
//   void finish(Context&, const RunEnd&);      after the loop, failed or not
//   void write_final(const std::filesystem::path& dir);  files of a successful run
//   void summarise(nlohmann::json& summary, const RunEnd&) const;  its fields of summary.json
#include <chrono>
#include <exception>
#include <stdexcept>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cases/registry.hpp"
#include "cases/run_summary.hpp"
#include "cases/scheme_keys.hpp"
#include "distributed/comm.hpp"
#include "distributed/domain.hpp"
#include "distributed/snapshot_share.hpp"
#include "driver/restart.hpp"
#include "driver/run_loop.hpp"
#include "io/checkpoint.hpp"
#include "io/run_options.hpp"
#include "io/run_output.hpp"

namespace rsph {

// Thrown on the other ranks when rank 0 met an error it reports itself (main prints nothing for it).
struct OtherRankFailed : std::runtime_error {
    OtherRankFailed() : std::runtime_error("stopped: another rank failed") {}
};

// How the time loop ended, whatever the case.
struct RunEnd {
    std::string failure;  // empty on success
    std::uint64_t steps = 0;
    double time = 0.0;
    double wall_seconds = 0.0;
    double wall_seconds_before = 0.0;  // of the runs this one continues (--restart), up to their checkpoint
    double updates_per_second = 0.0;
};

// What the command line reports of a run of a case without a typed result of its own: the
// failure, the counts, one line of what ran, and the errors against a reference if there are any.
inline CaseOutcome case_outcome(const RunEnd& end, const io::Params& p, int dimension, std::size_t particles,
                                const std::optional<ReferenceErrors>& errors = std::nullopt) {
    CaseOutcome o;
    o.failure = end.failure;
    o.steps = end.steps;
    o.wall_seconds = end.wall_seconds;
    o.errors = errors;
    char line[512];
    std::snprintf(line, sizeof line, "%s: %s, %dD, %zu particles, %llu steps to t = %g in %.2f s (%.3g particle-updates/s)",
                  p.source.c_str(), p.string("scheme").c_str(), dimension, particles,
                  static_cast<unsigned long long>(end.steps), end.time, end.wall_seconds, end.updates_per_second);
    o.lines.push_back(line);
    if (errors) {
        std::snprintf(line, sizeof line, "L1 against the exact solution: rho %.6f v %.6f p %.6f e %.6f (%zu particles)",
                      errors->rho, errors->v, errors->p, errors->e, errors->particles);
        o.lines.push_back(line);
    }
    return o;
}

template <class Case>
RunEnd drive_case(Case& c, typename Case::Context& ctx, const io::Params& params, const RunOptions& opt) {
    using Context = typename Case::Context;
    const io::Schema& schema = c.schema();
    configure_step(ctx, params);
    ctx.reuse_neighbours = opt.reuse_neighbours;
    c.set_up(ctx);
    RunEnd end;
    nlohmann::json restored_outputs = nlohmann::json::array();
    if (opt.restart) {
        auto read_case = [&](const io::CheckpointHeader& h) {
            end.wall_seconds_before = h.has("wall_seconds") ? h.real("wall_seconds") : 0.0;
            c.restore(h);
        };
        restored_outputs = restore_checkpoint(ctx, *opt.restart, params, schema, read_case);
    } else {
        c.initialise(ctx);
    }
    // A distributed run: every rank laid out (or read) the same particles and keeps its share;
    // the ranks write each snapshot together (snapshot_share.hpp), rank 0 every other file.
    const Comm& comm = Comm::world();
    std::optional<Domain<Context::dimension>> domain;
    if (comm.distributed()) {
        domain.emplace(comm, ctx.box);
        domain->distribute(ctx.parts);
        ctx.domain = &*domain;
        ctx.share_prepared_state();
    }
    std::optional<io::RunOutput> out;
    std::exception_ptr open_failure;
    if (opt.out && comm.root()) {
        try {
            out.emplace(io::open_run_output(*opt.out, restored_outputs, opt.restart.has_value()));
        } catch (...) {
            open_failure = std::current_exception();
        }
    }
    if (comm.any(open_failure != nullptr)) {
        if (open_failure) std::rethrow_exception(open_failure);
        throw OtherRankFailed();
    }
    const std::string scheme_name(to_string(ctx.scheme.kind));
    // Call f with the run's particles as one process holds them (rank 0 only, where distributed).
    auto with_all_particles = [&](Context& cx, auto&& f) {
        if (!cx.domain) return f(cx);
        Particles<Context::dimension> all = cx.domain->gather(cx.parts);
        if (!comm.root()) return;
        std::swap(cx.parts, all);
        f(cx);
        std::swap(cx.parts, all);
    };
    auto write_snapshot = [&](Context& cx) {
        if (!opt.out) return;
        const std::string name = comm.broadcast(out ? out->next_snapshot_name() : std::string(), 0);
        const io::XdmfEntry entry = write_particle_snapshot(cx, *opt.out / name, scheme_name, c.units());
        if (out) out->add_snapshot(entry);
    };
    auto on_output = [&](Context& context) {
        write_snapshot(context);
        if constexpr (requires { c.on_output(context, &*out); })
            with_all_particles(context, [&](Context& cx) { c.on_output(cx, out ? &*out : nullptr); });
    };
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    auto on_checkpoint = [&](Context& cx, CheckpointState<Context>& raw) {
        if (cx.domain) {
            raw.parts = cx.domain->gather(raw.parts);  // after the step: no halo copies
            if (!comm.root()) return;
        }
        if (!out) return;
        nlohmann::json meta = checkpoint_header(cx, raw, params, schema, *out);
        meta["wall_seconds"] = end.wall_seconds_before + elapsed();
        c.save(meta);
        io::write_checkpoint(*opt.out / "checkpoint.bin", raw.parts, meta);
    };
    RunControl ctl;
    ctl.t_end = params.real("t_end");
    ctl.output_interval = params.real("output.interval");
    ctl.checkpoint_interval = params.real("checkpoint.interval");
    ctl.max_steps = params.real("limits.max_steps");
    Progress progress(comm.root() ? opt.progress : Progress::Mode::off, opt.progress_every);
    std::optional<io::WriteError> write_failure;  // recorded in summary.json, then thrown
    try {
        run_loop(ctx, ctl, on_output, progress, on_checkpoint);
    } catch (const RunFailure& f) {
        end.failure = f.what();
    } catch (const io::WriteError& e) {
        write_failure = e;
        end.failure = e.what();
    }
    end.wall_seconds = elapsed();
    end.updates_per_second = progress.updates_per_second();
    end.steps = ctx.step;
    end.time = ctx.time;
    const StageTimers timers = ctx.timers;
    const DensityDiagnostics density = ctx.density_total;
    const DomainStats decomposition = domain ? domain->stats() : DomainStats{};
    if (ctx.domain) {
        ctx.parts = ctx.domain->gather(ctx.parts);  // rank 0: all of them; the others: none
        ctx.domain = nullptr;
    }
    c.finish(ctx, end);
    if (!out) return end;
    if (end.failure.empty()) {
        try {
            c.write_final(*opt.out);
        } catch (const io::WriteError& e) {
            write_failure = e;
            end.failure = e.what();
        }
    }
    nlohmann::json j = run_summary(params, schema, {c.name, end.failure, end.steps, end.time, end.wall_seconds,
                                                    opt.threads, &timers});
    j["particle_updates_per_second"] = end.updates_per_second;
    j["wall_seconds_total"] = end.wall_seconds_before + end.wall_seconds;
    j["density_iteration"] = {{"requeried", density.requeried}, {"not_converged", density.not_converged},
                              {"max_iterations", density.max_iterations_used}};
    j["ranks"] = comm.size();
    j["threads_per_rank"] = opt.threads;
    if (comm.distributed())
        j["decomposition"] = {{"sorts", decomposition.sorts}, {"halo_exchanges", decomposition.exchanges},
                              {"halo_kept", decomposition.kept}, {"halo_widened", decomposition.widened},
                              {"halo_fraction_rank0", decomposition.halo_fraction()},
                              {"exchange_seconds_rank0", decomposition.exchange_seconds}};
    c.summarise(j, end);
    io::write_summary(*opt.out / "summary.json", j, write_failure);
    return end;
}

}  // namespace rsph
