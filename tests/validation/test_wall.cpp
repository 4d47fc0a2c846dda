// A solid wall at rest (boundary/wall_states.hpp), in 2D: gas moving onto the wall stops at it
// behind a reflected shock with the exact pressure of the symmetric Riemann problem; none passes
// it, and the wall does (almost) no work on the gas.
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <cmath>
#include <string>

#include "boundary/wall_states.hpp"
#include "graph/step_context.hpp"
#include "graph/step_graph.hpp"
#include "riemann/solver.hpp"

namespace {

constexpr double gamma_air = 1.4, w_in = 0.3;  // inflow speed, Mach 0.25
constexpr int nx = 16, ny = 64;                 // fluid cells; unit spacing, rho = p = 1

struct WallRun {
    rsph::Particles<2> parts;
    double time = 0.0, kinetic0 = 0.0, internal0 = 0.0, kinetic = 0.0, internal = 0.0;
};

// Periodic in x; wall ghosts below y = 0 and above y = ny; all fluid moving down at w_in.
WallRun run_wall(rsph::SchemeKind kind, double t_end, bool walls = true) {
    auto ctx = rsph::make_context<2>(rsph::shared_params({"kernel_gradient=plain", "cfl=0.3"}));
    ctx.scheme.kind = kind;
    ctx.scheme.gamma = gamma_air;
    if (walls)
        ctx.ghost_states = [&ctx](rsph::Particles<2>& p, const rsph::NeighbourCandidates& cand) {
            rsph::mirror_wall_states<2, rsph::StepContext<2>::kernel>(p, ctx.box, cand, ctx.eos(), ctx.body_acceleration);
        };
    ctx.pair_block = 128;
    const int g = static_cast<int>(std::ceil(3.0 * ctx.density.h_factor)) + 1;
    ctx.box.lo = rsph::Vec<2>(0.0, -g);
    ctx.box.hi = rsph::Vec<2>(nx, ny + g);
    ctx.box.periodic = {true, false};
    std::uint64_t id = 0;
    for (int j = -g; j < ny + g; ++j)
        for (int i = 0; i < nx; ++i) {
            const bool fluid = j >= 0 && j < ny;
            ctx.parts.append(rsph::Vec<2>(i + 0.5, j + 0.5), rsph::Vec<2>(0.0, fluid ? -w_in : 0.0), 1.0, 1.0, 1.0,
                             1.0 / (gamma_air - 1.0), ctx.density.h_factor, id++,
                             fluid ? rsph::ParticleKind::fluid : rsph::ParticleKind::wall);
        }
    WallRun out;
    auto energies = [&](double& kin, double& in) {
        kin = in = 0.0;
        for (std::size_t i = 0; i < ctx.parts.size(); ++i)
            if (ctx.parts.kind[i] == rsph::ParticleKind::fluid) {
                kin += 0.5 * ctx.parts.m[i] * ctx.parts.v[i].squaredNorm();
                in += ctx.parts.m[i] * ctx.parts.e[i];
            }
    };
    energies(out.kinetic0, out.internal0);
    rsph::StepGraph<rsph::StepContext<2>> graph(ctx);
    while (ctx.time < t_end) {
        ctx.dt_limit = t_end - ctx.time;
        graph.run_step();
    }
    energies(out.kinetic, out.internal);
    out.time = ctx.time;
    out.parts = std::move(ctx.parts);
    return out;
}

// Mean pressure and normal velocity of the fluid in ylo <= y < yhi.
void band_means(const rsph::Particles<2>& p, double ylo, double yhi, double& pm, double& vm) {
    double n = 0.0;
    pm = vm = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == rsph::ParticleKind::fluid && p.x[i][1] >= ylo && p.x[i][1] < yhi) {
            pm += p.p[i];
            vm += p.v[i][1];
            n += 1.0;
        }
    pm /= n;
    vm /= n;
}

// The wall is the symmetry plane of (rho, +w, p) | (rho, -w, p): the gas behind the reflected
// shock is at rest at this pressure.
double reflected_shock_pressure() {
    return rsph::riemann::star_state(rsph::riemann::SolverKind::exact, {1.0, w_in, 1.0}, {1.0, -w_in, 1.0}, gamma_air).p;
}

// When the reflected shock is 24 spacings from the wall.
double reflected_shock_time() {
    const double ps = reflected_shock_pressure();
    const double ratio = ((gamma_air + 1.0) * ps + (gamma_air - 1.0)) / ((gamma_air - 1.0) * ps + gamma_air + 1.0);
    return 24.0 * (ratio - 1.0) / w_in;  // shock speed w / (ratio - 1): mass balance, wall frame
}

}  // namespace

TEST_CASE("wall: gas moving onto a wall stops behind the exact reflected shock, and the wall does no work") {
    const double p_star = reflected_shock_pressure(), t_end = reflected_shock_time();
    using Case = std::pair<std::string, rsph::SchemeKind>;
    for (const auto& [name, kind] : {Case{"rsph", rsph::SchemeKind::rsph}, Case{"gsph", rsph::SchemeKind::gsph},
                                     Case{"sph", rsph::SchemeKind::sph}}) {
        CAPTURE(name);
        const WallRun r = run_wall(kind, t_end);
        double pm, vm;
        band_means(r.parts, 3.0, 15.0, pm, vm);
        double ymin = 1e300;
        for (std::size_t i = 0; i < r.parts.size(); ++i)
            if (r.parts.kind[i] == rsph::ParticleKind::fluid) ymin = std::min(ymin, r.parts.x[i][1]);
        // the walls do no work: the fluid's energy changes only by the small mismatch of the
        // mirrored states (and, for SPH, forward Euler's error)
        const double e0 = r.kinetic0 + r.internal0, e1 = r.kinetic + r.internal;
        MESSAGE(name << ": p behind the reflected shock " << pm << " (exact " << p_star << "), v_y " << vm
                     << ", lowest fluid y " << ymin << ", energy change " << (e1 - e0) / r.kinetic0
                     << " of the initial kinetic energy");
        CHECK(pm == doctest::Approx(p_star).epsilon(0.01));
        CHECK(std::abs(vm) < 0.02 * w_in);
        CHECK(ymin > 0.0);
        // measured: RSPH 0.9 %, GSPH 0.14 %, SPH (forward Euler) 1.8 %; frozen ghosts -23 % (below)
        CHECK(std::abs(e1 - e0) < (kind == rsph::SchemeKind::sph ? 0.03 : 0.015) * r.kinetic0);
    }
}

TEST_CASE("wall: ghosts frozen at the initial state (the ambient at rest) take energy from the gas") {
    // the same run with the ghosts' state frozen: the energy check above can fail. The pressure
    // behind the shock comes out near the exact one here (1.402), as the fluid is squeezed
    // against the fixed ghosts; later the gas bounces off (v_y +0.05 at t = 40).
    const double p_star = reflected_shock_pressure();
    const WallRun r = run_wall(rsph::SchemeKind::rsph, reflected_shock_time(), false);
    double pm, vm;
    band_means(r.parts, 3.0, 15.0, pm, vm);
    MESSAGE("frozen ghosts: p " << pm << " (exact " << p_star << "), v_y " << vm << ", energy change "
                                << (r.kinetic + r.internal - r.kinetic0 - r.internal0) / r.kinetic0);
    CHECK(std::abs(r.kinetic + r.internal - r.kinetic0 - r.internal0) > 0.1 * r.kinetic0);  // measured -23 %
}

