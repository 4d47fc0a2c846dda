// The lattice of the multi-D cases (cases/lattice_case.hpp): masses, spacing, smoothing lengths,
// IDs and the L1 errors against an exact state.
#include <doctest/doctest.h>

#include <cmath>
#include <tuple>

#include "cases/lattice_case.hpp"

using rsph::Vec;

TEST_CASE("lattice: each particle carries its cell's mass, h = h_factor dx, IDs in lattice order") {
    rsph::LatticeProblem<2> pr;
    pr.box.lo = Vec<2>(-1.0, -1.0);
    pr.box.hi = Vec<2>(1.0, 1.0);
    pr.box.periodic = {true, true};
    pr.cells = 8;
    pr.state = [](const Vec<2>& x) {
        rsph::LatticeState s;
        s.rho = x[1] < 0.0 ? 1.0 : 2.0;
        s.p = 2.5;
        s.v = {0.5, -0.25, 0.0};
        return s;
    };
    const rsph::IdealGas eos{5.0 / 3.0};
    const auto p = rsph::lay_lattice(pr, 1.2, eos);
    REQUIRE(p.size() == 64);
    const double dx = 0.25;
    for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(p.id[i] == i);
        CHECK(p.x[i][0] == -1.0 + (static_cast<double>(i % 8) + 0.5) * dx);  // x fastest
        CHECK(p.x[i][1] == -1.0 + (static_cast<double>(i / 8) + 0.5) * dx);
        const double rho = p.x[i][1] < 0.0 ? 1.0 : 2.0;
        CHECK(p.m[i] == rho * dx * dx);
        CHECK(p.h[i] == 1.2 * dx);
        CHECK(p.e[i] == doctest::Approx(2.5 / ((5.0 / 3.0 - 1.0) * rho)));
        CHECK(p.vhalf[i] == p.v[i]);
        CHECK(p.kind[i] == rsph::ParticleKind::fluid);
    }
    // masses sum to the integral of rho over the box: 1 * 2 + 2 * 2
    double mass = 0.0;
    for (double m : p.m) mass += m;
    CHECK(mass == doctest::Approx(6.0));
}

TEST_CASE("lattice: L1 errors are zero against the state itself and the offset against a shifted one") {
    rsph::LatticeProblem<2> pr;
    pr.box.periodic = {true, true};
    pr.cells = 4;
    pr.state = [](const Vec<2>& x) {
        rsph::LatticeState s;
        s.rho = 1.0 + x[0];
        s.p = 1.0;
        return s;
    };
    const rsph::IdealGas eos{1.4};
    auto p = rsph::lay_lattice(pr, 1.0, eos);
    const auto exact = [&](const Vec<2>& x) {
        const double rho = 1.0 + x[0];
        return std::tuple{rho, Vec<2>(Vec<2>::Zero()), 1.0, eos.internal_energy(rho, 1.0)};
    };
    const auto zero = rsph::l1_errors(p, exact, [](const Vec<2>&) { return true; });
    CHECK(zero.particles == 16);
    CHECK(zero.rho == 0.0);
    CHECK(zero.v == 0.0);
    CHECK(zero.p == doctest::Approx(0.0));
    for (auto& v : p.v) v = Vec<2>(0.3, 0.4);  // |v - 0| = 0.5 everywhere
    for (auto& r : p.rho) r += 0.1;
    const auto off = rsph::l1_errors(p, exact, [](const Vec<2>& x) { return x[0] < 0.5; });
    CHECK(off.particles == 8);
    CHECK(off.v == doctest::Approx(0.5));
    CHECK(off.rho == doctest::Approx(0.1));
}
