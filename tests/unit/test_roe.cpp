// Roe-averaged linearised solver (engine/riemann/roe.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "riemann/exact.hpp"
#include "riemann/roe.hpp"
#include "riemann_problems.hpp"

using rsph::riemann::ExactSolution;
using rsph::riemann::mirrored;
using rsph::riemann::Primitive;
using rsph::riemann::RoeSolution;
using rsph::riemann::sound_speed;
using rsph::test::finite;
using rsph::test::random_state;
using rsph::test::RiemannCase;
using rsph::test::same;

namespace {

constexpr double gamma_ = 1.4;

// The shared set plus two problems that stress the Roe average.
const std::vector<RiemannCase>& problems() {
    static const std::vector<RiemannCase> cases = [] {
        std::vector<RiemannCase> v = rsph::test::riemann_problems();
        v.push_back({"u* beyond u~+c~", {1000.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}});
        v.push_back({"density floor", {1e-3, 0.0, 1.0}, {1e3, 0.0, 1e-3}});
        return v;
    }();
    return cases;
}

}  // namespace

TEST_CASE("roe: Roe averages") {
    const Primitive L{1.0, 0.2, 1.0}, R{0.25, -0.4, 0.1795};
    const auto avg = rsph::riemann::roe_average(L, R, gamma_);
    const double sl = 1.0, sr = 0.5;
    CHECK(avg.rho == doctest::Approx(std::sqrt(L.rho * R.rho)).epsilon(1e-15));
    CHECK(avg.u == doctest::Approx((sl * L.u + sr * R.u) / (sl + sr)).epsilon(1e-15));
    // c~^2 = (gamma - 1)(H~ - u~^2/2) with the textbook enthalpy average (Toro eq. 11.60).
    const auto H = [](const Primitive& w) { return gamma_ / (gamma_ - 1.0) * w.p / w.rho + 0.5 * w.u * w.u; };
    const double Ht = (sl * H(L) + sr * H(R)) / (sl + sr);
    CHECK(avg.c2 == doctest::Approx((gamma_ - 1.0) * (Ht - 0.5 * avg.u * avg.u)).epsilon(1e-14));
    CHECK(avg.c == doctest::Approx(std::sqrt(avg.c2)).epsilon(1e-15));
}

TEST_CASE("roe: weak problems agree with the exact solver") {
    const Primitive L{1.0, 0.01, 1.0}, R{0.99, 0.0, 0.985};
    const RoeSolution r(L, R, gamma_);
    const ExactSolution e(L, R, gamma_);
    CHECK(std::abs(r.star().p - e.star().p) < 1e-3 * e.star().p);
    CHECK(std::abs(r.star().u - e.star().u) < 1e-3);
    CHECK(std::abs(r.rho_star_left() - e.rho_star_left()) < 1e-3);
    CHECK(std::abs(r.rho_star_right() - e.rho_star_right()) < 1e-3);
    const Primitive L2{1.0, 0.005, 1.0}, R2{0.995, 0.0, 0.9925};
    const double err1 = std::abs(r.star().p - e.star().p);
    const double err2 = std::abs(RoeSolution(L2, R2, gamma_).star().p - ExactSolution(L2, R2, gamma_).star().p);
    CHECK(err2 < 0.3 * err1);  // second order in the jump
}

TEST_CASE("roe: pure contact and uniform state are exact (bitwise)") {
    const Primitive L{1.0, 0.3, 0.7}, R{0.125, 0.3, 0.7};
    const RoeSolution contact(L, R, gamma_);
    CHECK(contact.star().p == 0.7);
    CHECK(contact.star().u == 0.3);
    CHECK(contact.rho_star_left() == L.rho);
    CHECK(contact.rho_star_right() == R.rho);
    CHECK_FALSE(contact.vacuum());
    CHECK(same(contact.sample(0.29), L));
    CHECK(same(contact.sample(0.31), R));

    const RoeSolution uniform(L, L, gamma_);
    CHECK(uniform.star().p == L.p);
    CHECK(uniform.star().u == L.u);
    CHECK(uniform.S_L() == L.u - sound_speed(L, gamma_));
    for (double xi : {-5.0, -0.5, 0.0, 0.3, 0.5, 5.0}) CHECK(same(uniform.sample(xi), L));
}

TEST_CASE("roe: linearised star state and sampling regions") {
    for (const auto& c : problems()) {
        CAPTURE(c.name);
        const RoeSolution r(c.L, c.R, gamma_);
        const auto avg = r.average();
        const double z = avg.rho * avg.c;
        if (!r.vacuum()) CHECK(r.star().p == doctest::Approx(0.5 * (c.L.p + c.R.p) - 0.5 * z * (c.R.u - c.L.u)).epsilon(1e-14));
        CHECK(r.star().u == doctest::Approx(0.5 * (c.L.u + c.R.u) - (c.R.p - c.L.p) / (2.0 * z)).epsilon(1e-14));
        CHECK(r.S_L() == avg.u - avg.c);
        CHECK(r.S_R() == avg.u + avg.c);
        CHECK(r.S_M() == r.star().u);
        CHECK(same(r.sample(r.S_L()), c.L));
        CHECK(same(r.sample(r.S_R()), c.R));
        CHECK(same(r.sample(-1e6), c.L));
        CHECK(same(r.sample(1e6), c.R));
        // Anywhere between the acoustic waves: the star p and u (even when u* lies outside them).
        for (int k = 1; k < 10; ++k) {
            const double xi = r.S_L() + (r.S_R() - r.S_L()) * k / 10.0;
            const Primitive w = r.sample(xi);
            CHECK(w.p == r.star().p);
            CHECK(w.u == r.star().u);
            CHECK(w.rho == (xi <= r.star().u ? r.rho_star_left() : r.rho_star_right()));
        }
    }
    const RoeSolution beyond({1000.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, gamma_);
    CHECK(beyond.star().u > beyond.S_R());
    CHECK(same(beyond.sample(beyond.S_R() + 1e-9), {1.0, 0.0, 0.01}));
}

TEST_CASE("roe: positivity clamps") {
    for (const auto& c : {RiemannCase{"Toro 2", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},
                          RiemannCase{"vacuum", {1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}}}) {
        CAPTURE(c.name);
        const RoeSolution r(c.L, c.R, gamma_);
        CHECK(r.star().p == 0.0);  // linearised p* < 0, clamped
        CHECK(r.vacuum());
        CHECK(r.star().u == 0.0);
        CHECK(r.rho_star_left() > 0.0);
        CHECK(r.rho_star_right() > 0.0);
        for (int k = 0; k <= 2000; ++k) {
            const Primitive w = r.sample(-10.0 + 20.0 * k / 2000.0);
            CHECK(finite(w));
            CHECK(w.rho > 0.0);
            CHECK(w.p >= 0.0);
        }
    }
    // Hot light gas against cold dense gas: the linear rho*_L would be < 0; the isentrope is used.
    const Primitive L{1e-3, 0.0, 1.0}, R{1e3, 0.0, 1e-3};
    const RoeSolution r(L, R, gamma_);
    REQUIRE(L.rho + (r.star().p - L.p) / r.average().c2 < 0.0);
    CHECK(r.rho_star_left() == doctest::Approx(L.rho * std::pow(r.star().p / L.p, 1.0 / gamma_)).epsilon(1e-14));
    CHECK(r.rho_star_left() > 0.0);
}

TEST_CASE("roe: mirror symmetry (L, R) <-> (R', L') is bitwise") {
    const auto wave_speeds = [](const RoeSolution& a, const RoeSolution& b) {
        CHECK(a.S_L() == -b.S_R());
        CHECK(a.S_R() == -b.S_L());
    };
    rsph::test::check_mirror_symmetry<RoeSolution>(problems(), gamma_, wave_speeds);
}

TEST_CASE("roe: Galilean invariance") {
    for (const auto& c : problems()) {
        CAPTURE(c.name);
        for (double U : {0.75, -3.0}) {
            const RoeSolution a(c.L, c.R, gamma_);
            const RoeSolution b({c.L.rho, c.L.u + U, c.L.p}, {c.R.rho, c.R.u + U, c.R.p}, gamma_);
            const double vs = std::max({std::abs(a.S_L()), std::abs(a.S_R()), std::abs(a.S_M()), std::abs(U)});
            CHECK(std::abs(b.S_L() - (a.S_L() + U)) <= 1e-14 * vs);
            CHECK(std::abs(b.S_R() - (a.S_R() + U)) <= 1e-14 * vs);
            CHECK(std::abs(b.star().u - (a.star().u + U)) <= 1e-14 * vs);
            const double ps = c.L.p + c.R.p + a.average().rho * a.average().c * vs;  // pressure scale
            CHECK(std::abs(b.star().p - a.star().p) <= 1e-14 * ps);
        }
    }
}

TEST_CASE("roe: robust and mirror-symmetric over random positive states") {
    for (std::uint64_t n = 0; n < 20000; ++n) {
        const Primitive L = random_state(3, 2 * n), R = random_state(3, 2 * n + 1);
        const RoeSolution r(L, R, gamma_);
        const RoeSolution m(mirrored(R), mirrored(L), gamma_);
        CHECK(r.star().p == m.star().p);
        CHECK(r.star().u == -m.star().u);
        REQUIRE(std::isfinite(r.star().p));
        REQUIRE(std::isfinite(r.star().u));
        REQUIRE(r.star().p >= 0.0);
        REQUIRE(r.S_L() < r.S_R());
        REQUIRE(r.rho_star_left() > 0.0);
        REQUIRE(r.rho_star_right() > 0.0);
        for (double xi : {-1e4, -1.0, 0.0, 1.0, 1e4}) {
            const Primitive w = r.sample(xi);
            REQUIRE(finite(w));
            REQUIRE(w.rho > 0.0);
            REQUIRE(w.p >= 0.0);
        }
    }
}
