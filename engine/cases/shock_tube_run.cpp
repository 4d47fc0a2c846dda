#include "cases/shock_tube_run.hpp"

#include <sstream>

#include "cases/scheme_keys.hpp"
#include "cases/shock_tube_case.hpp"
#include "driver/case_driver.hpp"
#include "kernels/lattice_ratios.hpp"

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

// The shock tube as the case driver runs it: the lattices of make_shock_tube, closed by its
// far-field particles (which keep their state) or by the periodic box; at the end the exact
// profile (exact.csv) and the L1 errors of eq. (34).
template <class Kernel>
struct ShockTubeCase {
    using Context = StepContext<1, Kernel>;
    static constexpr const char* name = "shock_tube";
    explicit ShockTubeCase(ShockTubeResult& r) : res(r) {}
    ShockTubeResult& res;

    const io::Schema& schema() const { return shock_tube_schema(); }
    io::UnitSystem units() const { return {}; }
    void set_up(Context& ctx) {
        if (res.setup.match_density)
            res.setup.spacing_factor = lattice_ratios<Kernel>(res.setup.h_factor).ratio;
        ctx.parts = make_shock_tube(res.setup, Kernel::support_factor, ctx.box);
        res.start = conserved_totals(ctx.parts);
    }
    void initialise(Context&) {}
    void save(nlohmann::json& meta) const { meta["start"] = res.start.to_json(); }
    void restore(const io::CheckpointHeader& h) { res.start = h.read("start", ConservedTotals::from_json); }
    void finish(Context& ctx, const RunEnd& end) {
        res.steps = end.steps;
        res.time = end.time;
        res.wall_seconds = end.wall_seconds;
        res.end = conserved_totals(ctx.parts);
        res.timers = ctx.timers;
        res.density = ctx.density_total;
        if (end.failure.empty()) res.l1 = shock_tube_l1(res.setup, ctx.parts, ctx.time);
        res.final_state = std::move(ctx.parts);
    }
    void write_final(const std::filesystem::path& dir) const {
        io::write_text_atomic(dir / "exact.csv", exact_profile_csv(res.setup, res.final_state, res.time));
    }
    void summarise(nlohmann::json& j, const RunEnd& end) const {
        std::size_t fluid = 0;
        for (auto k : res.final_state.kind) fluid += k == ParticleKind::fluid;
        j["particles"] = {{"fluid", fluid}, {"boundary", res.final_state.size() - fluid}};
        j["conserved"] = {{"start", res.start.to_json()}, {"end", res.end.to_json()}};
        if (end.failure.empty())
            j["l1"] = {{"rho", res.l1.rho}, {"v", res.l1.v}, {"p", res.l1.p}, {"e", res.l1.e}, {"particles", res.l1.n}};
    }
};

}  // namespace

ShockTubeResult run_shock_tube(const io::Params& params, const ShockTubeOptions& opt) {
    ShockTubeResult res;
    res.setup = shock_tube_from_params(params);
    const RunEnd end = with_kernel<1>(kernel_of(params), [&]<class Kernel>() {
        ShockTubeCase<Kernel> c(res);
        StepContext<1, Kernel> ctx;
        return drive_case(c, ctx, params, opt);
    });
    res.failure = end.failure;  // a failure to write exact.csv comes after finish()
    return res;
}

}  // namespace rsph
