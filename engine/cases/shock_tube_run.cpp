#include "cases/shock_tube_run.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "cases/run_summary.hpp"
#include "cases/scheme_keys.hpp"
#include "cases/shock_tube_case.hpp"
#include "driver/restart.hpp"
#include "kernels/lattice_ratios.hpp"
#include "driver/run_loop.hpp"
#include "io/checkpoint.hpp"
#include "io/particle_snapshot.hpp"
#include "io/run_output.hpp"

namespace rsph {

namespace {

std::string exact_profile_csv(const ShockTubeSetup& s, const Particles<1>& p, double t) {
    double lo = s.x_max, hi = s.x_min;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid) continue;
        lo = std::min(lo, p.x[i][0]);
        hi = std::max(hi, p.x[i][0]);
    }
    const ExactTube exact(s);
    std::ostringstream os;
    os.precision(12);
    os << "x,rho,v,p,e\n";
    const int n = 4001;
    for (int k = 0; k < n; ++k) {
        const double x = lo + (hi - lo) * k / (n - 1);
        const TubeSample w = exact(x, t);
        os << x << ',' << w.rho << ',' << w.v << ',' << w.p << ',' << w.e << '\n';
    }
    return os.str();
}

}  // namespace

ShockTubeResult run_shock_tube(const io::Params& params, const ShockTubeOptions& opt) {
    ShockTubeResult res;
    res.setup = shock_tube_from_params(params);
    using Context = StepContext<1>;
    Context ctx;
    configure_step(ctx, params);
    ctx.reuse_neighbours = opt.reuse_neighbours;
    if (res.setup.match_density)
        res.setup.spacing_factor = lattice_ratios<Context::kernel>(res.setup.h_factor).ratio;
    ctx.parts = make_shock_tube(res.setup, Context::kernel::support_factor, ctx.box);

    res.start = conserved_totals(ctx.parts);
    nlohmann::json restored_outputs = nlohmann::json::array();
    if (opt.restart) {
        auto read_start = [&](const io::CheckpointHeader& h) {  // the totals of the run's t = 0
            res.start = h.read("start", ConservedTotals::from_json);
        };
        restored_outputs = restore_checkpoint(ctx, *opt.restart, params, shock_tube_schema(), read_start);
    }
    std::optional<io::RunOutput> out;
    if (opt.out) out.emplace(io::open_run_output(*opt.out, restored_outputs, opt.restart.has_value()));
    const std::string scheme_name(to_string(ctx.scheme.kind));
    auto on_output = [&](Context& c) {
        if (out) out->write_snapshot(io::to_snapshot(c.parts, c.time, c.box, scheme_name));
    };
    auto on_checkpoint = [&](Context& c, CheckpointState<Context>& raw) {
        if (!out) return;
        nlohmann::json meta = checkpoint_header(c, raw, params, shock_tube_schema(), *out);
        meta["start"] = res.start.to_json();
        io::write_checkpoint(*opt.out / "checkpoint.bin", raw.parts, meta);
    };
    RunControl ctl;
    ctl.t_end = params.real("t_end");
    ctl.output_interval = params.real("output.interval");
    ctl.checkpoint_interval = params.real("checkpoint.interval");
    Progress progress(opt.progress, opt.progress_every);

    const auto t0 = std::chrono::steady_clock::now();
    std::optional<io::WriteError> write_failure;  // recorded in summary.json, then thrown
    try {
        run_loop(ctx, ctl, on_output, progress, on_checkpoint);
    } catch (const RunFailure& f) {
        res.failure = f.what();
    } catch (const io::WriteError& e) {
        write_failure = e;
        res.failure = e.what();
    }
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.steps = ctx.step;
    res.time = ctx.time;
    res.end = conserved_totals(ctx.parts);
    res.timers = ctx.timers;
    res.density = ctx.density_total;
    if (res.failure.empty()) res.l1 = shock_tube_l1(res.setup, ctx.parts, ctx.time);
    res.final_state = std::move(ctx.parts);

    if (out) {
        if (res.failure.empty()) {
            try {
                io::write_text_atomic(*opt.out / "exact.csv", exact_profile_csv(res.setup, res.final_state, res.time));
            } catch (const io::WriteError& e) {
                write_failure = e;
                res.failure = e.what();
            }
        }
        io::write_summary(*opt.out / "summary.json", shock_tube_summary(params, res, opt), write_failure);
    }
    return res;
}

nlohmann::json shock_tube_summary(const io::Params& params, const ShockTubeResult& r, const ShockTubeOptions& opt) {
    nlohmann::json j = run_summary(params, shock_tube_schema(),
                                   {"shock_tube", r.failure, r.steps, r.time, r.wall_seconds, opt.threads, &r.timers});
    std::size_t fluid = 0;
    for (auto k : r.final_state.kind) fluid += k == ParticleKind::fluid;
    j["particles"] = {{"fluid", fluid}, {"boundary", r.final_state.size() - fluid}};
    j["conserved"] = {{"start", r.start.to_json()}, {"end", r.end.to_json()}};
    if (r.failure.empty())
        j["l1"] = {{"rho", r.l1.rho}, {"v", r.l1.v}, {"p", r.l1.p}, {"e", r.l1.e}, {"particles", r.l1.n}};
    j["density_iteration"] = {{"requeried", r.density.requeried}, {"not_converged", r.density.not_converged},
                              {"max_iterations", r.density.max_iterations_used}};
    return j;
}

}  // namespace rsph
