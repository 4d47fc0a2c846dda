// The whole step in 2D and 3D: on a closed (periodic) box every scheme keeps total momentum to
// round-off (each pair's state is the same from both sides), GSPH and RSPH with the time-centred
// update of eq. (25) also total energy, and a 2D run is bitwise the same on 1 and 2 threads
// (3D: test_scheme_properties.cpp); a uniform boost only translates the solution.
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "cases/conserved.hpp"
#include "graph/step_context.hpp"
#include "graph/step_graph.hpp"

namespace {

struct Variant {
    const char* name;
    rsph::SchemeKind kind;
    int gsph_order;
    rsph::riemann::SolverKind solver;
};

const Variant variants[] = {
    {"sph", rsph::SchemeKind::sph, 1, rsph::riemann::SolverKind::hllc},
    {"gsph order 1", rsph::SchemeKind::gsph, 1, rsph::riemann::SolverKind::hllc},
    {"gsph order 2", rsph::SchemeKind::gsph, 2, rsph::riemann::SolverKind::hllc},
    {"gsph roe", rsph::SchemeKind::gsph, 1, rsph::riemann::SolverKind::roe},
    {"rsph", rsph::SchemeKind::rsph, 1, rsph::riemann::SolverKind::hllc},
    {"rsph exact", rsph::SchemeKind::rsph, 1, rsph::riemann::SolverKind::exact},
};

// n^D jittered cells of a periodic box, a density jump (1 | 0.5) at half of x, uniform pressure,
// random subsonic velocities (|v_k| <= 0.15, c = 1.18 on the dense side); `steps` steps.
// `boost` is added to every velocity; `time` receives the final time.
template <int D>
rsph::Particles<D> run_box(const Variant& v, int n, int steps, int threads, rsph::ConservedTotals& start,
                           rsph::ConservedTotals& end, const rsph::Vec<D>& boost = rsph::Vec<D>::Zero(),
                           double* time = nullptr) {
    tbb::global_control g(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    auto ctx = rsph::make_context<D>(rsph::shared_params({"kernel_gradient=plain", "cfl=0.3"}));
    ctx.box.hi = rsph::Vec<D>::Constant(n);
    for (int k = 0; k < D; ++k) ctx.box.periodic[k] = true;
    ctx.scheme.kind = v.kind;
    ctx.scheme.gsph.order = v.gsph_order;
    ctx.scheme.solver = v.solver;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    const long cells = std::lround(std::pow(n, D));
    for (long c = 0; c < cells; ++c) {
        rsph::Vec<D> x, u;
        long rest = c;
        for (int k = 0; k < D; ++k) {
            x[k] = static_cast<double>(rest % n) + 0.5 + jitter(rng);
            rest /= n;
        }
        for (int k = 0; k < D; ++k) u[k] = jitter(rng) + boost[k];
        const double rho = x[0] < 0.5 * n ? 1.0 : 0.5;
        ctx.parts.append(x, u, rho, rho, 1.0, 2.5 / rho, ctx.density.h_factor, static_cast<std::uint64_t>(c),
                         rsph::ParticleKind::fluid);
    }
    start = rsph::conserved_totals(ctx.parts);
    rsph::StepGraph<rsph::StepContext<D>> graph(ctx);
    for (int s = 0; s < steps; ++s) {
        ctx.dt_limit = 1.0;
        graph.run_step();
    }
    end = rsph::conserved_totals(ctx.parts);
    if (time) *time = ctx.time;
    return ctx.parts;
}

template <int D>
void check_conservation(const Variant& v, int n) {
    rsph::ConservedTotals start, end;
    const auto p = run_box<D>(v, n, 12, 2, start, end);
    double scale = 0.0;  // momentum scale: the totals start near zero
    for (std::size_t i = 0; i < p.size(); ++i) scale += p.m[i] * p.v[i].norm();
    REQUIRE(scale > 0.01 * start.mass);
    CHECK(end.mass == start.mass);
    for (int k = 0; k < D; ++k) CHECK(std::abs(end.momentum[k] - start.momentum[k]) < 1e-13 * scale);
    MESSAGE(D << "D " << std::string(v.name) << ": energy drift " << (end.energy - start.energy) / start.energy);
    if (v.kind != rsph::SchemeKind::sph) CHECK(std::abs(end.energy - start.energy) < 1e-13 * start.energy);
    for (std::size_t i = 0; i < p.size(); ++i) REQUIRE(std::isfinite(p.e[i]));
}

}  // namespace

TEST_CASE("2D and 3D periodic boxes: momentum, and for GSPH/RSPH energy, conserved to round-off") {
    for (const auto& v : variants) {
        CAPTURE(v.name);
        check_conservation<2>(v, 32);
        check_conservation<3>(v, 9);
    }
}

TEST_CASE("2D box: bitwise identical results with 1 and 2 threads") {  // 1024 particles: several chunks
    for (const auto& v : variants) {
        CAPTURE(v.name);
        rsph::ConservedTotals s1, e1, s2, e2;
        const auto one = run_box<2>(v, 32, 6, 1, s1, e1);
        const auto two = run_box<2>(v, 32, 6, 2, s2, e2);
        CHECK(one.x == two.x);
        CHECK(one.v == two.v);
        CHECK(one.e == two.e);
        CHECK(one.rho == two.rho);
        CHECK(one.h == two.h);
    }
}

template <int D>
void check_boost(const Variant& v, int n) {
    rsph::Vec<D> boost;
    for (int k = 0; k < D; ++k) boost[k] = 0.7 - 0.3 * k;  // transonic, not along an axis
    rsph::ConservedTotals s0, e0, s1, e1;
    double t0 = 0.0, t1 = 0.0;
    const auto rest = run_box<D>(v, n, 10, 2, s0, e0, rsph::Vec<D>::Zero(), &t0);
    const auto moving = run_box<D>(v, n, 10, 2, s1, e1, boost, &t1);
    CHECK(t1 == doctest::Approx(t0).epsilon(1e-12));  // the time step does not see the frame
    // The spatial sort may order the two runs differently: match particles by id.
    std::vector<std::size_t> at(rest.size());
    for (std::size_t i = 0; i < moving.size(); ++i) at[moving.id[i]] = i;
    double dx = 0.0, dv = 0.0, de = 0.0;
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const std::size_t j = at[rest.id[i]];
        rsph::Vec<D> d = moving.x[j] - boost * t1 - rest.x[i];
        for (int k = 0; k < D; ++k) d[k] -= n * std::round(d[k] / n);  // periodic images
        dx = std::max(dx, d.norm());
        dv = std::max(dv, (moving.v[j] - boost - rest.v[i]).norm());
        de = std::max(de, std::abs(moving.e[j] - rest.e[i]) / rest.e[i]);
    }
    MESSAGE(D << "D " << std::string(v.name) << ": max |dx| " << dx << ", |dv| " << dv << ", |de|/e " << de);
    CHECK(dx < 1e-12);
    CHECK(dv < 1e-12);
    CHECK(de < 1e-12);
}

TEST_CASE("2D and 3D periodic boxes: a uniform boost only translates the solution") {
    for (const auto& v : variants) {
        CAPTURE(v.name);
        check_boost<2>(v, 32);
        check_boost<3>(v, 9);
    }
}
