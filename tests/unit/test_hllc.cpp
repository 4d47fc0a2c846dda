// HLLC solver (engine/riemann/hllc.hpp) and the solver dispatch (engine/riemann/solver.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"
#include "riemann/solver.hpp"
#include "riemann_problems.hpp"

using rsph::riemann::ExactSolution;
using rsph::riemann::HllcSolution;
using rsph::riemann::mirrored;
using rsph::riemann::Primitive;
using rsph::test::finite;
using rsph::test::random_state;
using rsph::test::RiemannCase;
using rsph::test::same;

namespace {

constexpr double gamma_ = 1.4;

}  // namespace

TEST_CASE("hllc: weak problems agree with the exact solver") {
    // 1% jumps: the HLLC star state is exact to first order, so the error is O(1e-4).
    const Primitive L{1.0, 0.01, 1.0}, R{0.99, 0.0, 0.985};
    const HllcSolution h(L, R, gamma_);
    const ExactSolution e(L, R, gamma_);
    CHECK(std::abs(h.star().p - e.star().p) < 1e-3 * e.star().p);
    CHECK(std::abs(h.star().u - e.star().u) < 1e-3);
    CHECK(std::abs(h.rho_star_left() - e.rho_star_left()) < 1e-3);
    CHECK(std::abs(h.rho_star_right() - e.rho_star_right()) < 1e-3);
    // Halving the amplitude cuts the error at least ~4x (second order in the jump).
    const Primitive L2{1.0, 0.005, 1.0}, R2{0.995, 0.0, 0.9925};
    const double err1 = std::abs(h.star().p - e.star().p);
    const double err2 = std::abs(HllcSolution(L2, R2, gamma_).star().p - ExactSolution(L2, R2, gamma_).star().p);
    CHECK(err2 < 0.3 * err1);
}

TEST_CASE("hllc: pure contact and uniform state are exact (bitwise)") {
    const Primitive L{1.0, 0.3, 0.7}, R{0.125, 0.3, 0.7};
    const HllcSolution contact(L, R, gamma_);
    CHECK(contact.star().p == 0.7);
    CHECK(contact.star().u == 0.3);
    CHECK(contact.S_M() == 0.3);
    CHECK(contact.rho_star_left() == L.rho);
    CHECK(contact.rho_star_right() == R.rho);
    CHECK_FALSE(contact.vacuum());
    CHECK(same(contact.sample(0.29), L));
    CHECK(same(contact.sample(0.31), R));

    const HllcSolution uniform(L, L, gamma_);
    CHECK(uniform.star().p == L.p);
    CHECK(uniform.star().u == L.u);
    for (double xi : {-5.0, -0.5, 0.0, 0.3, 0.5, 5.0}) CHECK(same(uniform.sample(xi), L));
}

TEST_CASE("hllc: wave ordering and sampling regions") {
    for (const auto& c : rsph::test::riemann_problems()) {
        CAPTURE(c.name);
        const HllcSolution h(c.L, c.R, gamma_);
        REQUIRE(h.S_L() < h.S_M());
        REQUIRE(h.S_M() < h.S_R());
        CHECK(same(h.sample(h.S_L() - 1.0), c.L));
        CHECK(same(h.sample(h.S_L()), c.L));  // xi <= S_L -> L
        CHECK(same(h.sample(h.S_R()), c.R));  // xi >= S_R -> R
        CHECK(same(h.sample(h.S_R() + 1.0), c.R));
        CHECK(same(h.sample(-1e6), c.L));
        CHECK(same(h.sample(1e6), c.R));
        const Primitive sl = h.sample(0.5 * (h.S_L() + h.S_M()));
        const Primitive sr = h.sample(0.5 * (h.S_M() + h.S_R()));
        CHECK(same(sl, {h.rho_star_left(), h.S_M(), h.star().p}));
        CHECK(same(sr, {h.rho_star_right(), h.S_M(), h.star().p}));
        CHECK(h.sample(h.S_M()).rho == h.rho_star_left());  // S_L < xi <= S_M -> left star
        CHECK(h.star().u == h.S_M());
    }
}

TEST_CASE("hllc: positivity in strong rarefactions (Toro test 2, vacuum generation)") {
    for (const auto& c : {RiemannCase{"Toro 2", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},
                          RiemannCase{"vacuum", {1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}}}) {
        CAPTURE(c.name);
        const HllcSolution h(c.L, c.R, gamma_);
        CHECK(std::isfinite(h.star().p));
        CHECK(h.star().p >= 0.0);
        CHECK(h.star().p == 0.0);  // the raw HLLC p* is negative here and gets clamped
        CHECK(h.vacuum());
        CHECK(h.star().u == 0.0);
        CHECK(h.rho_star_left() > 0.0);
        CHECK(h.rho_star_right() > 0.0);
        for (int k = 0; k <= 2000; ++k) {
            const Primitive w = h.sample(-10.0 + 20.0 * k / 2000.0);
            CHECK(finite(w));
            CHECK(w.rho > 0.0);
            CHECK(w.p >= 0.0);
        }
    }
}

TEST_CASE("hllc: mirror symmetry (L, R) <-> (R', L') is bitwise") {
    const auto wave_speeds = [](const HllcSolution& a, const HllcSolution& b) {
        CHECK(a.S_L() == -b.S_R());
        CHECK(a.S_R() == -b.S_L());
    };
    rsph::test::check_mirror_symmetry<HllcSolution>(rsph::test::riemann_problems(), gamma_, wave_speeds);
}

TEST_CASE("hllc: Galilean invariance") {
    for (const auto& c : rsph::test::riemann_problems()) {
        CAPTURE(c.name);
        for (double U : {0.75, -3.0}) {
            const HllcSolution a(c.L, c.R, gamma_);
            const HllcSolution b({c.L.rho, c.L.u + U, c.L.p}, {c.R.rho, c.R.u + U, c.R.p}, gamma_);
            const double vs = std::max({std::abs(a.S_L()), std::abs(a.S_R()), std::abs(U)});  // velocity scale
            CHECK(std::abs(b.S_L() - (a.S_L() + U)) <= 1e-14 * vs);
            CHECK(std::abs(b.S_M() - (a.S_M() + U)) <= 1e-14 * vs);
            CHECK(std::abs(b.S_R() - (a.S_R() + U)) <= 1e-14 * vs);
            CHECK(std::abs(b.star().u - (a.star().u + U)) <= 1e-14 * vs);
            const double ps = c.L.p + c.R.p + c.L.rho * vs * vs + c.R.rho * vs * vs;  // pressure scale
            CHECK(std::abs(b.star().p - a.star().p) <= 1e-14 * ps);
        }
    }
}

TEST_CASE("hllc: robust and mirror-symmetric over random positive states") {
    for (std::uint64_t n = 0; n < 20000; ++n) {
        const Primitive L = random_state(5, 2 * n), R = random_state(5, 2 * n + 1);
        const HllcSolution h(L, R, gamma_);
        const HllcSolution m(mirrored(R), mirrored(L), gamma_);
        CHECK(h.star().p == m.star().p);
        CHECK(h.star().u == -m.star().u);
        REQUIRE(std::isfinite(h.star().p));
        REQUIRE(std::isfinite(h.star().u));
        REQUIRE(h.star().p >= 0.0);
        REQUIRE(h.S_L() < h.S_M());
        REQUIRE(h.S_M() < h.S_R());
        REQUIRE(h.rho_star_left() > 0.0);
        REQUIRE(h.rho_star_right() > 0.0);
        REQUIRE(std::isfinite(h.rho_star_left()));
        REQUIRE(std::isfinite(h.rho_star_right()));
    }
}

TEST_CASE("solver dispatch: names and switch") {
    using rsph::riemann::parse_solver_kind;
    using rsph::riemann::SolverKind;
    for (SolverKind k : {SolverKind::hllc, SolverKind::roe, SolverKind::exact}) {
        const auto parsed = parse_solver_kind(rsph::riemann::to_string(k));
        REQUIRE(parsed.has_value());
        CHECK(*parsed == k);
    }
    CHECK(rsph::riemann::to_string(SolverKind::hllc) == "hllc");
    CHECK(rsph::riemann::to_string(SolverKind::roe) == "roe");
    CHECK(rsph::riemann::to_string(SolverKind::exact) == "exact");
    CHECK_FALSE(parse_solver_kind("HLLC ").has_value());
    CHECK_FALSE(parse_solver_kind("").has_value());
    CHECK_FALSE(parse_solver_kind("godunov").has_value());

    const Primitive L{1.0, 0.0, 1.0}, R{0.25, 0.0, 0.1795};
    const auto h = rsph::riemann::star_state(SolverKind::hllc, L, R, gamma_);
    CHECK(h.p == HllcSolution(L, R, gamma_).star().p);
    CHECK(h.u == HllcSolution(L, R, gamma_).star().u);
    const auto r = rsph::riemann::star_state(SolverKind::roe, L, R, gamma_);
    CHECK(r.p == rsph::riemann::RoeSolution(L, R, gamma_).star().p);
    CHECK(r.u == rsph::riemann::RoeSolution(L, R, gamma_).star().u);
    const auto e = rsph::riemann::star_state(SolverKind::exact, L, R, gamma_);
    CHECK(e.p == ExactSolution(L, R, gamma_).star().p);
    CHECK(e.u == ExactSolution(L, R, gamma_).star().u);
    for (double xi : {-2.0, -0.3, 0.1, 0.6, 0.9, 3.0}) {
        CHECK(same(rsph::riemann::sample_solution(SolverKind::hllc, L, R, gamma_, xi), HllcSolution(L, R, gamma_).sample(xi)));
        CHECK(same(rsph::riemann::sample_solution(SolverKind::roe, L, R, gamma_, xi),
                   rsph::riemann::RoeSolution(L, R, gamma_).sample(xi)));
        CHECK(same(rsph::riemann::sample_solution(SolverKind::exact, L, R, gamma_, xi), ExactSolution(L, R, gamma_).sample(xi)));
    }
}
