#pragma once
// The time loop: steps the task graph to t_end, landing exactly on each output time, stops at the
// first unphysical state, and reports progress.
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/parallel.hpp"
#include "graph/step_graph.hpp"
#include "io/progress.hpp"

namespace rsph {

class RunFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RunControl {
    double t_end = 0.0;
    double output_interval = 0.0;      // 0: initial and final state only
    double checkpoint_interval = 0.0;  // 0: no checkpoints
    // limits.max_steps: a run still short of t_end after this many steps stops (a case's estimate
    // of its steps comes from its initial states, which a run may leave far behind)
    double max_steps = std::numeric_limits<double>::infinity();
};

// What a checkpoint holds of the step that reached its time: the particles and the run's counters
// as they were right after it, before anything was recomputed from them. (An output at the same
// time prepares neighbours and densities next; a run continued from the checkpoint does that work
// itself, and counts it.)
template <class Context>
struct CheckpointState {
    decltype(Context::parts) parts;
    StageTimers timers;
    DensityDiagnostics density_total;
};

struct NoCheckpoint {
    template <class C, class P>
    void operator()(C&, P&) const {}
};

// The first fluid particle whose state is non-finite or non-physical, or size() if none. h is
// checked after every step too: its prediction (stages/density.hpp) goes below zero first where
// particles collapse onto each other, a step before positions turn NaN, and names the culprit
// rather than a neighbour it poisons.
template <int D>
std::size_t first_bad_particle(const Particles<D>& p, bool check_density, const std::uint8_t* skip = nullptr) {
    return parallel_find_first(p.size(), [&](std::size_t i) {
        if (p.kind[i] != ParticleKind::fluid || (skip && skip[i])) return false;
        if (!p.x[i].allFinite() || !p.v[i].allFinite() || !std::isfinite(p.e[i]) || !(p.e[i] > 0.0)) return true;
        if (!std::isfinite(p.h[i]) || !(p.h[i] > 0.0)) return true;
        return check_density && (!std::isfinite(p.rho[i]) || !(p.rho[i] > 0.0));
    });
}

template <int D>
std::string describe_bad_particle(const Particles<D>& p, std::size_t i, std::uint64_t step, double time) {
    std::ostringstream os;
    os.precision(17);
    os << "state turned non-physical at step " << step << " (t = " << time << "): particle id " << p.id[i]
       << " has x = " << p.x[i].transpose() << ", v = " << p.v[i].transpose() << ", e = " << p.e[i]
       << ", rho = " << p.rho[i] << ", h = " << p.h[i];
    return os.str();
}

// on_output(ctx) is called with a prepared state at t = 0, at every output time and at t_end;
// on_checkpoint(ctx, state) after that, with the CheckpointState of the step that reached the
// checkpoint time, so a run continued from it repeats the same steps bit for bit.
template <class Context, class OnOutput, class OnCheckpoint = NoCheckpoint>
void run_loop(Context& ctx, const RunControl& ctl, OnOutput&& on_output, Progress& progress,
              OnCheckpoint&& on_checkpoint = {}) {
    StepGraph<Context> graph(ctx);
    auto check = [&](bool density) {
        const std::size_t bad = first_bad_particle(ctx.parts, density, ctx.domain ? ctx.domain->halo_mask() : nullptr);
        if (!ctx.domain) {
            if (bad != ctx.parts.size()) throw RunFailure(describe_bad_particle(ctx.parts, bad, ctx.step, ctx.time));
            return;
        }
        // Every rank stops alike, naming the first bad particle of the global order (what one
        // process names), found by its owner.
        const Comm& comm = ctx.domain->comm();
        const double mine = bad != ctx.parts.size() ? static_cast<double>(ctx.domain->key(bad)) : HUGE_VAL;
        const double first = ctx.domain->min(mine);
        if (first == HUGE_VAL) return;
        const int from = static_cast<int>(comm.max(mine == first ? comm.rank() : -1));
        const std::string what = comm.rank() == from ? describe_bad_particle(ctx.parts, bad, ctx.step, ctx.time) : std::string();
        throw RunFailure(comm.broadcast(what, from));
    };
    if (!ctx.prepared) ctx.prepare();
    check(true);
    if (ctx.time == 0.0 || ctx.step == 0) on_output(ctx);

    auto next_after = [&](double t, double interval) {
        if (interval <= 0.0) return ctl.t_end;
        const double k = std::floor(t / interval + 1e-9) + 1.0;
        return std::min(k * interval, ctl.t_end);
    };
    double next_output = next_after(ctx.time, ctl.output_interval);
    double next_checkpoint = ctl.checkpoint_interval > 0.0 ? next_after(ctx.time, ctl.checkpoint_interval) : ctl.t_end;
    double target = std::min(next_output, next_checkpoint);
    progress.start(ctx.time, ctl.t_end);
    while (ctx.time < ctl.t_end) {
        const double remaining = target - ctx.time;
        ctx.dt_limit = remaining;
        graph.run_step();
        if (ctx.dt == remaining) ctx.time = target;  // land exactly on the output time
        check(false);
        if (!(ctx.dt > 0.0) || !std::isfinite(ctx.dt))
            throw RunFailure("time step collapsed to " + std::to_string(ctx.dt) + " at step " + std::to_string(ctx.step));
        if (static_cast<double>(ctx.step) >= ctl.max_steps && ctx.time < ctl.t_end) {
            std::ostringstream os;
            os.precision(6);
            os << "reached limits.max_steps = " << ctl.max_steps << " steps at t = " << ctx.time << ", short of t_end = "
               << ctl.t_end << " (dt = " << ctx.dt << "); raise it with --set limits.max_steps=N";
            throw RunFailure(os.str());
        }
        const bool checkpoint = ctl.checkpoint_interval > 0.0 && ctx.time >= next_checkpoint;
        std::optional<CheckpointState<Context>> raw;
        if (checkpoint) {
            raw = CheckpointState<Context>{ctx.parts, ctx.timers, ctx.density_total};
            // A continued run has no neighbour lists and builds them at its first neighbour stage;
            // so does this run, so that both then rebuild and re-query alike and their counters
            // stay equal (how long lists are kept never changes results: neighbours/candidates.hpp).
            ctx.rebuild_next = true;
        }
        if (ctx.time >= next_output) {
            ctx.prepare();
            check(true);
            on_output(ctx);
            next_output = next_after(ctx.time, ctl.output_interval);
        }
        if (checkpoint) {
            on_checkpoint(ctx, *raw);
            next_checkpoint = next_after(ctx.time, ctl.checkpoint_interval);
        }
        target = std::min(next_output, next_checkpoint);
        progress.update(ctx.time, ctx.step, ctx.dt, ctx.domain ? ctx.domain->global_count() : ctx.parts.size());
    }
    progress.finish(ctx.time, ctx.step, ctx.domain ? ctx.domain->global_count() : ctx.parts.size());
}

}  // namespace rsph
