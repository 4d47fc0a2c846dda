// The kernel's lattice density and gradient ratios (kernels/lattice_ratios.hpp): they are what the
// density and gradient stages give on periodic lattices in 1D and 3D, they agree with the
// Poisson-summation values of the Gaussian's aliasing, a shock tube laid out with the first starts
// at the case's densities, and the second makes the gradient of a linear field exact.
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <type_traits>

#include "cases/lattice_box.hpp"
#include "cases/shock_tube.hpp"
#include "core/box.hpp"
#include "core/eos.hpp"
#include "core/particles.hpp"
#include "kernels/gaussian.hpp"
#include "kernels/lattice_ratios.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/kdtree.hpp"
#include "stages/density.hpp"
#include "stages/gradients.hpp"

using namespace rsph;

namespace {

template <int D>
void sum_density(Particles<D>& p, const Box<D>& box, const DensityParams& prm) {
    const IdealGas eos{1.4};
    KdTree<D> tree;
    tree.build(p.x, box);
    NeighbourCandidates cand;
    query_candidates<D, GaussianKernel<D>>(tree, p, prm.search_margin, cand);
    const auto diag = summation_density<D, GaussianKernel<D>>(p, box, tree, cand, prm, eos);
    REQUIRE(diag.not_converged == 0);
}

// rho dx^d / m of particle 0 of an unjittered periodic lattice box (cases/lattice_box.hpp: unit
// spacing and mass) after the engine's neighbour and density stages.
template <int D>
double summed_ratio(int cells, double h_factor) {
    auto ctx = make_context<D>(shared_params({"kernel_gradient=plain", "cfl=0.3"}));
    ctx.density.h_factor = h_factor;
    LatticeBox b;
    b.n = cells;
    b.jitter = 0.0;
    b.vjitter = 0.0;
    make_lattice_box<D>(b, ctx);
    ctx.stage_neighbours();
    ctx.stage_density();
    REQUIRE(ctx.density_diag.not_converged == 0);
    return ctx.parts.rho[0];
}

}  // namespace

TEST_CASE("lattice density: the ratio is the density stage's sum on periodic lattices") {
    for (const double hf : {0.8, 0.9, 1.0, 1.1, 1.3}) {
        CAPTURE(hf);
        const auto r = lattice_ratios<GaussianKernel<1>>(hf);
        CHECK(std::abs(summed_ratio<1>(64, hf) / r.ratio - 1.0) < 1e-9);
        if (hf != 1.0) CHECK(r.h_over_dx == doctest::Approx(hf / r.ratio).epsilon(1e-13));
    }
    for (const double hf : {0.9, 1.2}) {
        CAPTURE(hf);
        const auto r = lattice_ratios<GaussianKernel<3>>(hf);
        CHECK(std::abs(summed_ratio<3>(12, hf) / r.ratio - 1.0) < 1e-9);
    }
}

TEST_CASE("lattice density: the 1D bias is the Gaussian's aliasing, 2 exp(-pi^2 (h/dx)^2), less the cut at 3h") {
    // Poisson summation of the untruncated Gaussian at unit spacing: sum_k exp(-k^2/s^2)/(s sqrt(pi))
    // = 1 + 2 sum_n exp(-(pi n s)^2). The kernel drops the points beyond 3s and divides by erf(3).
    const double pi = std::numbers::pi;
    for (const double hf : {0.7, 0.8, 0.9, 1.0, 1.2}) {
        CAPTURE(hf);
        const auto r = lattice_ratios<GaussianKernel<1>>(hf);
        const double s = r.h_over_dx;
        double alias = 0.0, cut = 0.0;
        for (int n = 1; n <= 4; ++n) alias += 2.0 * std::exp(-pi * pi * n * n * s * s);
        for (int k = 1; k < 40; ++k)
            if (k > 3.0 * s) cut += 2.0 * std::exp(-k * k / (s * s)) / (s * std::sqrt(pi));
        CHECK(r.ratio == doctest::Approx((1.0 + alias - cut) / std::erf(3.0)).epsilon(1e-12));
    }
    CHECK(lattice_ratios<GaussianKernel<1>>(0.9).ratio - 1.0 == doctest::Approx(6.86e-4).epsilon(0.01));
    CHECK(std::abs(lattice_ratios<GaussianKernel<1>>(1.1).ratio - 1.0) < 5e-5);
}

TEST_CASE("lattice density: a matched shock tube starts at the case's densities, a plain one above them") {
    for (const bool matched : {true, false}) {
        CAPTURE(matched);
        ShockTubeSetup s;
        s.x_min = -0.4;
        s.x_max = 0.4;
        s.left = {1.0, 0.0, 1.0};
        s.right = {0.25, 0.0, 0.1795};
        s.mass = 0.003;
        s.h_factor = 0.9;
        s.spacing_factor = matched ? lattice_ratios<GaussianKernel<1>>(s.h_factor).ratio : 1.0;
        Box<1> box;
        Particles<1> p = make_shock_tube(s, GaussianKernel<1>::support_factor, box);
        DensityParams prm = density_from_params(shared_params());
        prm.h_factor = s.h_factor;
        sum_density(p, box, prm);
        double worst_left = 0.0, worst_right = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double x = p.x[i][0];
            if (p.kind[i] != ParticleKind::fluid || std::abs(x) < 0.05) continue;  // the jump's own smoothing
            double& w = x < 0.0 ? worst_left : worst_right;
            w = std::max(w, std::abs(p.rho[i] / (x < 0.0 ? s.left.rho : s.right.rho) - 1.0));
            if (matched) CHECK(std::abs(p.p[i] / (x < 0.0 ? s.left.p : s.right.p) - 1.0) < 1e-9);
        }
        if (matched) {
            CHECK(worst_left < 1e-9);  // the ends too: the boundary layers complete the lattice
            CHECK(worst_right < 1e-9);
        } else {
            CHECK(worst_left == doctest::Approx(6.86e-4).epsilon(0.01));
            CHECK(worst_right == doctest::Approx(6.86e-4).epsilon(0.01));
        }
    }
}

TEST_CASE("lattice density: the gradient ratio is the SPH gradient of a linear field; calibrated, it is exact") {
    // GSPH order 2's gradient stage on an unjittered periodic lattice with p = 1 + 0.01 x in the
    // middle (the wrap breaks linearity only within the support of the ends).
    auto slope = [](auto dim, double hf, double scale) {
        constexpr int D = decltype(dim)::value;
        auto ctx = make_context<D>(shared_params({"kernel_gradient=plain", "cfl=0.3"}));
        ctx.density.h_factor = hf;
        LatticeBox b;
        b.n = D == 1 ? 64 : 14;
        b.jitter = 0.0;
        b.vjitter = 0.0;
        make_lattice_box<D>(b, ctx);
        ctx.stage_neighbours();
        ctx.stage_density();
        for (std::size_t i = 0; i < ctx.parts.size(); ++i) ctx.parts.p[i] = 1.0 + 0.01 * ctx.parts.x[i][0];
        PrimitiveGradients<D> grad;
        primitive_gradients<D, GaussianKernel<D>>(ctx.parts, ctx.box, ctx.candidates, grad, scale);
        double worst = 0.0;  // the particle closest to the centre of the box
        for (std::size_t i = 0; i < ctx.parts.size(); ++i) {
            bool centre = true;
            for (int k = 0; k < D; ++k) centre = centre && std::abs(ctx.parts.x[i][k] - 0.5 * b.n) < 1.0;
            if (centre) worst = grad.p[i][0] / 0.01;
        }
        return worst;
    };
    for (const double hf : {0.9, 1.1}) {
        CAPTURE(hf);
        const auto r1 = lattice_ratios<GaussianKernel<1>>(hf);
        CHECK(slope(std::integral_constant<int, 1>{}, hf, 1.0) == doctest::Approx(r1.gradient).epsilon(1e-10));
        CHECK(slope(std::integral_constant<int, 1>{}, hf, 1.0 / r1.gradient) == doctest::Approx(1.0).epsilon(1e-10));
        const auto r3 = lattice_ratios<GaussianKernel<3>>(hf);
        CHECK(slope(std::integral_constant<int, 3>{}, hf, 1.0) == doctest::Approx(r3.gradient).epsilon(1e-10));
        CHECK(slope(std::integral_constant<int, 3>{}, hf, 1.0 / r3.gradient) == doctest::Approx(1.0).epsilon(1e-10));
    }
    // Poisson summation: the aliasing of x W'(x) is that of W times 1 - 2 pi^2 s^2, s = h/dx
    const auto r = lattice_ratios<GaussianKernel<1>>(0.9);
    const double pi = std::numbers::pi, s = r.h_over_dx;
    const double alias = 2.0 * (1.0 - 2.0 * pi * pi * s * s) * std::exp(-pi * pi * s * s);
    CHECK(r.gradient * r.ratio - 1.0 == doctest::Approx(alias).epsilon(0.02));  // the cut at 3h: the rest
    CHECK(r.gradient == doctest::Approx(0.98872).epsilon(1e-5));
}
