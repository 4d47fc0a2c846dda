// Summation density with the consistent smoothing length (stages/density.hpp): on uniform
// periodic lattices rho -> m/dx^d and h -> h_factor dx, the h-rho relation holds to the requested
// tolerance, a wrong starting h still converges (re-querying the neighbours when h outgrows its
// candidate radius), boundary particles keep their state, and p, c follow the ideal-gas EOS.
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "core/box.hpp"
#include "core/eos.hpp"
#include "core/particles.hpp"
#include "kernels/gaussian.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/kdtree.hpp"
#include "stages/density.hpp"
#include "stages/integrate.hpp"

using namespace rsph;

namespace {

constexpr double rho0 = 1.7;  // lattice density m / dx^d

// A periodic lattice of `cells`^D particles, spacing dx, h = h_start, a varying e.
template <int D>
Particles<D> lattice(int cells, double dx, double h_start, Box<D>& box) {
    for (int k = 0; k < D; ++k) {
        box.lo[k] = -0.3;
        box.hi[k] = -0.3 + cells * dx;
        box.periodic[k] = true;
    }
    const double m = rho0 * std::pow(dx, D);
    Particles<D> p;
    std::uint64_t id = 0;
    const int total = static_cast<int>(std::lround(std::pow(cells, D)));
    for (int c = 0; c < total; ++c) {
        Vec<D> x;
        int rest = c;
        for (int k = 0; k < D; ++k) {
            x[k] = box.lo[k] + (rest % cells + 0.5) * dx;
            rest /= cells;
        }
        const double e = 1.0 + 0.5 * std::sin(0.37 * c);
        p.append(x, Vec<D>::Zero(), m, 0.0, 0.0, e, h_start, id++, ParticleKind::fluid);
    }
    return p;
}

template <int D>
DensityDiagnostics run_density(Particles<D>& p, const Box<D>& box, const DensityParams& prm, const IdealGas& eos) {
    KdTree<D> tree;
    tree.build(p.x, box);
    NeighbourCandidates cand;
    query_candidates<D, GaussianKernel<D>>(tree, p, prm.search_margin, cand);
    return summation_density<D, GaussianKernel<D>>(p, box, tree, cand, prm, eos);
}

struct Worst {
    double rho = 0.0, h = 0.0, residual = 0.0, eos = 0.0;
};

// Largest relative errors over the fluid particles: rho against rho0, h against h_factor dx, the
// h-rho residual (as the stage defines it, relative to rho), and p, c against the EOS.
template <int D>
Worst worst_errors(const Particles<D>& p, double dx, const DensityParams& prm, const IdealGas& eos) {
    Worst w;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid) continue;
        w.rho = std::max(w.rho, std::abs(p.rho[i] / rho0 - 1.0));
        w.h = std::max(w.h, std::abs(p.h[i] / (prm.h_factor * dx) - 1.0));
        const double target = p.m[i] * std::pow(prm.h_factor, D) / std::pow(p.h[i], D);
        w.residual = std::max(w.residual, std::abs(p.rho[i] - target) / p.rho[i]);
        w.residual = std::max(w.residual, std::abs(p.h[i] - h_from_density<D>(p.m[i], p.rho[i], prm.h_factor)) / p.h[i]);
        w.eos = std::max(w.eos, std::abs(p.p[i] - eos.pressure(p.rho[i], p.e[i])));
        w.eos = std::max(w.eos, std::abs(p.c[i] - eos.sound_speed(p.rho[i], p.p[i])));
    }
    return w;
}

// Relative accuracy of the converged lattice density. The truncation of the kernel at 3h limits
// it: about 6.9e-4 (h_factor 0.9) and 9.4e-6 (h_factor 1.2) in 1D, for any dx.
double lattice_tolerance(double h_factor) { return h_factor < 1.0 ? 1e-3 : 2e-5; }

}  // namespace

TEST_CASE("density: 1D periodic lattice converges to m/dx with h = h_factor dx") {
    const IdealGas eos{5.0 / 3.0};
    const double dx = 1.0 / 400.0;
    for (double hf : {0.9, 1.2}) {
        for (double start : {1.0, 0.5, 2.0}) {  // correct, 2x too small, 2x too large
            CAPTURE(hf);
            CAPTURE(start);
            DensityParams prm = density_from_params(shared_params());
            prm.h_factor = hf;
            Box<1> box;
            auto p = lattice<1>(400, dx, start * hf * dx, box);
            const auto diag = run_density(p, box, prm, eos);
            CHECK(diag.not_converged == 0);
            CHECK(diag.max_iterations_used > 0);
            if (start == 1.0) CHECK(diag.requeried == 0);
            // h must double: the support outgrows the 1.2x candidate radius
            if (start == 0.5) CHECK(diag.requeried == p.size());
            const Worst w = worst_errors(p, dx, prm, eos);
            const double tol = lattice_tolerance(hf);
            CHECK(w.rho < tol);
            CHECK(w.h < tol);
            CHECK(w.residual <= prm.tolerance * (1.0 + 1e-6));
            CHECK(w.eos == 0.0);
        }
    }
}

TEST_CASE("density: the 1D lattice error is the truncation's, and shrinks with h_factor") {
    // From h_factor 0.9 to 1.2 the error drops from the aliasing level (~7e-4) to the truncation
    // level (~1e-5 for h_factor >= 1, oscillating in sign with h_factor): the kernel is cut at 3h.
    const IdealGas eos{1.4};
    const double dx = 0.01;
    double err[2];
    int k = 0;
    for (double hf : {0.9, 1.2}) {
        DensityParams prm = density_from_params(shared_params());
        prm.h_factor = hf;
        Box<1> box;
        auto p = lattice<1>(100, dx, hf * dx, box);
        run_density(p, box, prm, eos);
        err[k++] = worst_errors(p, dx, prm, eos).rho;
    }
    CHECK(err[0] > 5e-4);
    CHECK(err[0] < 1e-3);
    CHECK(err[1] > 1e-6);
    CHECK(err[1] < 2e-5);
}

TEST_CASE("density: the requested tolerance of the h-rho relation is met") {
    const IdealGas eos{1.4};
    const double dx = 1.0 / 200.0;
    for (double tol : {1e-4, 1e-7, 1e-12}) {
        CAPTURE(tol);
        DensityParams prm = density_from_params(shared_params());
        prm.h_factor = 1.2;
        prm.tolerance = tol;
        Box<1> box;
        auto p = lattice<1>(200, dx, 0.8 * 1.2 * dx, box);
        const auto diag = run_density(p, box, prm, eos);
        CHECK(diag.not_converged == 0);
        CHECK(worst_errors(p, dx, prm, eos).residual <= tol * (1.0 + 1e-6));
    }
}

TEST_CASE("density: too few iterations are reported as not converged") {
    const IdealGas eos{1.4};
    const double dx = 1.0 / 200.0;
    DensityParams prm = density_from_params(shared_params());
    prm.max_iterations = 2;
    Box<1> box;
    auto p = lattice<1>(200, dx, 0.5 * prm.h_factor * dx, box);
    const auto diag = run_density(p, box, prm, eos);
    CHECK(diag.not_converged == p.size());
    CHECK(diag.max_iterations_used == 2);
}

TEST_CASE("density: 3D periodic lattice converges to m/dx^3") {
    const IdealGas eos{1.4};
    const double dx = 0.05;
    SUBCASE("h_factor 1.2, correct and 2x too small start") {
        for (double start : {1.0, 0.5}) {
            CAPTURE(start);
            DensityParams prm = density_from_params(shared_params());
            prm.h_factor = 1.2;
            Box<3> box;
            auto p = lattice<3>(12, dx, start * prm.h_factor * dx, box);  // support 3.6 dx < L/2
            const auto diag = run_density(p, box, prm, eos);
            CHECK(diag.not_converged == 0);
            if (start == 1.0) CHECK(diag.requeried == 0);
            if (start == 0.5) CHECK(diag.requeried == p.size());
            const Worst w = worst_errors(p, dx, prm, eos);
            CHECK(w.rho < 1e-3);
            CHECK(w.h < 1e-3);
            CHECK(w.residual <= prm.tolerance * (1.0 + 1e-6));
            CHECK(w.eos == 0.0);
        }
    }
    SUBCASE("h_factor 0.9, 2x too large start") {
        DensityParams prm = density_from_params(shared_params());
        prm.h_factor = 0.9;
        Box<3> box;
        // the starting candidate radius 1.2 * 3 * 1.8 dx = 6.48 dx stays below L/2 = 7 dx
        auto p = lattice<3>(14, dx, 2.0 * prm.h_factor * dx, box);
        const auto diag = run_density(p, box, prm, eos);
        CHECK(diag.not_converged == 0);
        const Worst w = worst_errors(p, dx, prm, eos);
        CHECK(w.rho < 1e-3 * 3.0);  // three axes of aliasing at h_factor 0.9
        CHECK(w.h < 1e-3);
        CHECK(w.residual <= prm.tolerance * (1.0 + 1e-6));
    }
}

TEST_CASE("density: boundary particles keep their prescribed state") {
    const IdealGas eos{1.4};
    const double dx = 0.01;
    const double m = rho0 * dx;
    Box<1> box;
    box.lo[0] = 0.0;
    box.hi[0] = 1.0;
    box.periodic[0] = false;
    Particles<1> p;
    std::uint64_t id = 0;
    const int nb = 5, nf = 100;
    for (int i = 0; i < nf + 2 * nb; ++i) {
        const bool boundary = i < nb || i >= nf + nb;
        Vec<1> x;
        x[0] = (i - nb + 0.5) * dx;
        const std::size_t k = p.append(x, Vec<1>::Zero(), m, boundary ? 3.3 : 1.0, boundary ? 5.5 : 0.0, 2.0,
                                       boundary ? 0.7 * dx : 0.9 * dx, id++,
                                       boundary ? ParticleKind::boundary : ParticleKind::fluid);
        if (boundary) p.c[k] = 11.0;
    }
    DensityParams prm = density_from_params(shared_params());
    const auto diag = run_density(p, box, prm, eos);
    CHECK(diag.not_converged == 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        CAPTURE(i);
        if (p.kind[i] == ParticleKind::boundary) {
            CHECK(p.rho[i] == 3.3);
            CHECK(p.h[i] == 0.7 * dx);
            CHECK(p.p[i] == 5.5);
            CHECK(p.c[i] == 11.0);
        } else {
            // the boundary layers complete the lattice, so every fluid particle sees m/dx
            CHECK(std::abs(p.rho[i] / rho0 - 1.0) < 1e-3);
            CHECK(p.p[i] == eos.pressure(p.rho[i], p.e[i]));
            CHECK(p.c[i] == eos.sound_speed(p.rho[i], p.p[i]));
        }
    }
}

// A homologous expansion x(t) = x0 (1 + k t) scales the summation density's root exactly,
// h(t) = h(0) (1 + k t): linear in time, so the h the integration extrapolates with dh/dt of the
// last step (stages/integrate.hpp) is the root, and from the third solve on one sum per particle
// suffices (without the extrapolation the 1 % change per step takes two or more).
TEST_CASE("density: h extrapolated with dh/dt needs one sum per particle on a homologous expansion") {
    const IdealGas eos{1.4};
    Box<1> box;
    box.lo[0] = -100.0;
    box.hi[0] = 100.0;
    const double dx = 0.5, k = 1.0, dt = 0.01;
    for (const bool extrapolate : {true, false}) {
        CAPTURE(extrapolate);
        Particles<1> p;
        for (int i = -40; i <= 40; ++i) {
            Vec<1> x, v;
            x[0] = i * dx;
            v[0] = k * x[0];
            const std::size_t a = p.append(x, v, 1.0, 0.0, 0.0, 1.0, 0.9 * dx, static_cast<std::uint64_t>(i + 40),
                                           ParticleKind::fluid);
            p.vhalf[a] = v;
        }
        DensityParams prm = density_from_params(shared_params());
        run_density(p, box, prm, eos);
        const double h0 = p.h[40];
        for (int step = 1; step <= 5; ++step) {
            if (!extrapolate) std::fill(p.dhdt.begin(), p.dhdt.end(), 0.0);
            integrate(p, box, dt);
            KdTree<1> tree;
            tree.build(p.x, box);
            NeighbourCandidates cand;
            query_candidates<1, GaussianKernel<1>>(tree, p, prm.search_margin, cand);
            const auto diag = summation_density<1, GaussianKernel<1>>(p, box, tree, cand, prm, eos, dt);
            CAPTURE(step);
            CHECK(diag.not_converged == 0);
            if (step >= 2) {
                if (extrapolate)
                    CHECK(diag.evaluations == p.size());
                else
                    CHECK(diag.evaluations >= 2 * p.size());
            }
            // the root of the expanded lattice: h scales with the positions
            CHECK(p.h[40] == doctest::Approx(h0 * (1.0 + k * dt * step)).epsilon(1e-9));
        }
    }
}
