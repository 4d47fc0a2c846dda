// Exact Riemann solver (engine/riemann/exact.hpp): Toro's tests, wave structure, vacuum, symmetry.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "riemann/exact.hpp"
#include "riemann/sequence.hpp"
#include "riemann_problems.hpp"

using rsph::riemann::ExactSolution;
using rsph::riemann::mirrored;
using rsph::riemann::Primitive;
using rsph::riemann::sound_speed;
using rsph::test::finite;
using rsph::test::random_state;
using rsph::test::same;

namespace {

constexpr double gamma_ = 1.4;

bool close_rel(double a, double b, double rtol) { return std::abs(a - b) <= rtol * std::max(std::abs(a), std::abs(b)); }

}  // namespace

TEST_CASE("exact: Toro's five tests, star pressure and velocity (Toro table 4.2)") {
    struct Row {
        Primitive L, R;
        double p, u;
    };
    // Table values are rounded (and T5's data are themselves rounded T3/T4 states), so compare
    // to 1e-5 relative; T2's p* is printed with three digits only.
    const Row rows[] = {
        {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.30313, 0.92745},
        {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 460.894, 19.5975},
        {{1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 46.0950, -6.19633},
        {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 1691.64, 8.68975},
    };
    for (const auto& row : rows) {
        const ExactSolution s(row.L, row.R, gamma_);
        CHECK_FALSE(s.vacuum());
        CHECK(close_rel(s.star().p, row.p, 1e-5));
        CHECK(close_rel(s.star().u, row.u, 1e-5));
    }
    const ExactSolution t2({1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, gamma_);
    CHECK_FALSE(t2.vacuum());
    CHECK(std::abs(t2.star().p - 0.00189) < 5e-6);
    CHECK(t2.star().u == 0.0);  // symmetric data: exactly zero
}

TEST_CASE("exact: paper Test 1 star state to 1e-6") {
    const ExactSolution s({1.0, 0.0, 1.0}, {0.25, 0.0, 0.1795}, gamma_);
    CHECK(close_rel(s.star().p, 0.429346, 1e-6));
    CHECK(close_rel(s.star().u, 0.673103, 1e-6));
}

TEST_CASE("exact: star densities of Toro test 1") {
    const ExactSolution s({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, gamma_);
    CHECK(std::abs(s.rho_star_left() - 0.42632) < 5e-6);   // behind the left rarefaction
    CHECK(std::abs(s.rho_star_right() - 0.26557) < 5e-6);  // behind the right shock
}

TEST_CASE("exact: wave structure of Toro test 1") {
    const Primitive L{1.0, 0.0, 1.0}, R{0.125, 0.0, 0.1};
    const ExactSolution s(L, R, gamma_);
    const double ps = s.star().p, us = s.star().u;
    const double cl = sound_speed(L, gamma_), cr = sound_speed(R, gamma_);
    const double head = L.u - cl;
    const double tail = us - cl * std::pow(ps / L.p, (gamma_ - 1.0) / (2.0 * gamma_));
    const double shock = R.u + cr * std::sqrt((gamma_ + 1.0) / (2.0 * gamma_) * ps / R.p + (gamma_ - 1.0) / (2.0 * gamma_));
    CHECK(std::abs(shock - 1.75216) < 5e-5);  // Toro sec. 4.3.3, fig. 4.7

    CHECK(same(s.sample(-100.0), L));
    CHECK(same(s.sample(head - 1e-9), L));
    CHECK(same(s.sample(100.0), R));
    CHECK(same(s.sample(shock + 1e-9), R));
    const Primitive left_star = s.sample(0.5 * (tail + us));
    CHECK(left_star.rho == s.rho_star_left());
    CHECK(left_star.u == us);
    CHECK(left_star.p == ps);
    const Primitive right_star = s.sample(0.5 * (us + shock));
    CHECK(right_star.rho == s.rho_star_right());
    CHECK(right_star.u == us);
    CHECK(right_star.p == ps);

    SUBCASE("inside the left fan: isentrope, Riemann invariant and u - c = xi") {
        const double entropy = L.p / std::pow(L.rho, gamma_);
        const double invariant = L.u + 2.0 * cl / (gamma_ - 1.0);
        for (int k = 1; k < 20; ++k) {
            const double xi = head + (tail - head) * k / 20.0;
            const Primitive w = s.sample(xi);
            const double c = sound_speed(w, gamma_);
            CHECK(close_rel(w.p / std::pow(w.rho, gamma_), entropy, 1e-12));
            CHECK(close_rel(w.u + 2.0 * c / (gamma_ - 1.0), invariant, 1e-12));
            CHECK(std::abs((w.u - c) - xi) < 1e-12);
            CHECK(w.rho < L.rho);
            CHECK(w.rho > s.rho_star_left());
        }
        // The fan joins its neighbours continuously.
        const Primitive near_tail = s.sample(tail - 1e-10);
        CHECK(std::abs(near_tail.rho - s.rho_star_left()) < 1e-8);
        CHECK(std::abs(near_tail.u - us) < 1e-8);
        CHECK(std::abs(near_tail.p - ps) < 1e-8);
        const Primitive near_head = s.sample(head + 1e-10);
        CHECK(std::abs(near_head.rho - L.rho) < 1e-8);
        CHECK(std::abs(near_head.u - L.u) < 1e-8);
        CHECK(std::abs(near_head.p - L.p) < 1e-8);
    }
}

TEST_CASE("exact: vacuum generation (1,-5,0.4 | 1,5,0.4)") {
    const Primitive L{1.0, -5.0, 0.4}, R{1.0, 5.0, 0.4};
    const ExactSolution s(L, R, gamma_);
    REQUIRE(s.vacuum());
    CHECK(s.star().p == 0.0);
    CHECK(s.star().u == 0.0);
    CHECK(s.rho_star_left() == 0.0);
    CHECK(s.rho_star_right() == 0.0);

    const double cl = sound_speed(L, gamma_);
    const double front_l = L.u + 2.0 * cl / (gamma_ - 1.0);  // left fan ends at the vacuum front
    for (int k = 0; k <= 4000; ++k) {
        const double xi = -10.0 + 20.0 * k / 4000.0;
        const Primitive w = s.sample(xi);
        CHECK(finite(w));
        CHECK(w.rho >= 0.0);
        CHECK(w.p >= 0.0);
        if (xi > front_l && xi < -front_l) {  // inside the vacuum: nothing, u = xi
            CHECK(w.rho == 0.0);
            CHECK(w.p == 0.0);
            CHECK(w.u == xi);
        }
    }
    CHECK(same(s.sample(-10.0), L));
    CHECK(same(s.sample(10.0), R));
    // The fan into vacuum is still isentropic with constant Riemann invariant.
    const double head = L.u - cl;
    for (int k = 1; k < 10; ++k) {
        const double xi = head + (front_l - head) * k / 10.0;
        const Primitive w = s.sample(xi);
        CHECK(close_rel(w.p / std::pow(w.rho, gamma_), L.p / std::pow(L.rho, gamma_), 1e-12));
        CHECK(close_rel(w.u + 2.0 * sound_speed(w, gamma_) / (gamma_ - 1.0), front_l, 1e-12));
    }
}

TEST_CASE("exact: pure contact and uniform state are reproduced bitwise") {
    const Primitive L{1.0, 0.3, 0.7}, R{0.125, 0.3, 0.7};
    const ExactSolution contact(L, R, gamma_);
    CHECK(contact.star().p == 0.7);
    CHECK(contact.star().u == 0.3);
    CHECK(contact.rho_star_left() == L.rho);
    CHECK(contact.rho_star_right() == R.rho);
    CHECK(same(contact.sample(0.29), L));
    CHECK(same(contact.sample(0.31), R));

    const ExactSolution uniform(L, L, gamma_);
    CHECK(uniform.star().p == L.p);
    CHECK(uniform.star().u == L.u);
    for (double xi : {-5.0, -0.5, 0.0, 0.3, 0.5, 5.0}) CHECK(same(uniform.sample(xi), L));
}

TEST_CASE("exact: mirror symmetry (L, R) <-> (R', L') is bitwise") {
    const auto vacuum = [](const ExactSolution& a, const ExactSolution& b) {
        CHECK(a.vacuum() == b.vacuum());
    };
    rsph::test::check_mirror_symmetry<ExactSolution>(rsph::test::riemann_problems(), gamma_, vacuum);
}

TEST_CASE("exact: Galilean invariance") {
    for (const auto& c : rsph::test::riemann_problems()) {
        CAPTURE(c.name);
        for (double U : {0.75, -3.0}) {
            const ExactSolution a(c.L, c.R, gamma_);
            const ExactSolution b({c.L.rho, c.L.u + U, c.L.p}, {c.R.rho, c.R.u + U, c.R.p}, gamma_);
            const double scale = std::abs(c.L.u) + std::abs(c.R.u) + std::abs(U) + sound_speed(c.L, gamma_) + sound_speed(c.R, gamma_);
            CHECK(std::abs(b.star().p - a.star().p) <= 1e-12 * std::max(c.L.p, c.R.p));
            CHECK(std::abs(b.star().u - (a.star().u + U)) <= 1e-12 * scale);
        }
    }
}

TEST_CASE("exact: robust over random positive states (finite, p* >= 0, f(p*) = 0)") {
    using rsph::riemann::detail::GasRatios;
    using rsph::riemann::detail::make_side;
    using rsph::riemann::detail::pressure_function;
    const GasRatios g(gamma_);
    int vacua = 0;
    for (std::uint64_t n = 0; n < 20000; ++n) {
        const Primitive L = random_state(11, 2 * n), R = random_state(11, 2 * n + 1);
        const ExactSolution s(L, R, gamma_);
        const auto star = s.star();
        REQUIRE(std::isfinite(star.p));
        REQUIRE(std::isfinite(star.u));
        REQUIRE(star.p >= 0.0);
        if (s.vacuum()) {
            ++vacua;
        } else {
            // The root solves f_L + f_R + du = 0 up to round-off of its terms.
            const double fl = pressure_function(star.p, make_side(L, gamma_), g).f;
            const double fr = pressure_function(star.p, make_side(R, gamma_), g).f;
            const double du = R.u - L.u;
            CHECK(std::abs(fl + fr + du) <= 1e-11 * (std::abs(fl) + std::abs(fr) + std::abs(du)));
        }
        for (double xi : {-1e4, -10.0, -1.0, -0.1, 0.0, 0.1, 1.0, 10.0, 1e4}) {
            const Primitive w = s.sample(xi);
            REQUIRE(finite(w));
            REQUIRE(w.rho >= 0.0);
            REQUIRE(w.p >= 0.0);
        }
    }
    CHECK(vacua > 0);  // the sweep does reach vacuum generation
}

TEST_CASE("exact: extreme ratios (1e-100 .. 1e100) stay finite and mirror-symmetric") {
    using rsph::riemann::uniform_from_counter;
    for (std::uint64_t n = 0; n < 5000; ++n) {
        const auto state = [&](std::uint64_t k) {
            return Primitive{std::pow(10.0, -20.0 + 40.0 * uniform_from_counter(17, 3 * k)),
                             1e3 * (2.0 * uniform_from_counter(17, 3 * k + 1) - 1.0),
                             std::pow(10.0, -100.0 + 200.0 * uniform_from_counter(17, 3 * k + 2))};
        };
        const Primitive L = state(2 * n), R = state(2 * n + 1);
        const ExactSolution a(L, R, gamma_);
        const ExactSolution b(mirrored(R), mirrored(L), gamma_);
        REQUIRE(std::isfinite(a.star().p));
        REQUIRE(std::isfinite(a.star().u));
        REQUIRE(a.star().p >= 0.0);
        CHECK(a.star().p == b.star().p);
        CHECK(a.star().u == -b.star().u);
        for (double xi : {-1e3, -1.0, 0.0, 1.0, 1e3}) {
            const Primitive w = a.sample(xi);
            REQUIRE(finite(w));
            REQUIRE(w.rho >= 0.0);
            REQUIRE(w.p >= 0.0);
        }
    }
}
