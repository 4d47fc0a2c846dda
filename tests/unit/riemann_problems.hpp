#pragma once
// Shared by the Riemann-solver tests (exact, HLLC, Roe): the problem set every solver is checked
// on, bitwise state comparison, deterministic random states over many decades, and the mirror
// symmetry check that each solver must pass bitwise.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "riemann/primitive.hpp"
#include "riemann/sequence.hpp"

namespace rsph::test {

using riemann::Primitive;

inline bool same(const Primitive& a, const Primitive& b) { return a.rho == b.rho && a.u == b.u && a.p == b.p; }

inline bool finite(const Primitive& w) { return std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p); }

struct RiemannCase {
    const char* name;
    Primitive L, R;
};

// Toro table 4.1 (data); the paper's Table 1, tests 1-4; a vacuum-generating and a strongly
// asymmetric problem.
inline const std::vector<RiemannCase>& riemann_problems() {
    static const std::vector<RiemannCase> cases{
        {"Toro 1", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}},
        {"Toro 2", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},
        {"Toro 3", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}},
        {"Toro 4", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}},
        {"Toro 5", {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}},
        {"paper 1", {1.0, 0.0, 1.0}, {0.25, 0.0, 0.1795}},
        {"paper 2", {1.0, 0.0, 1.0}, {0.5, 0.0, 0.2}},
        {"paper 3", {2.0, -1.0, 1.95}, {1.0, 1.0, 1.95}},
        {"paper 4", {1.0, 8.0, 2.4}, {0.5, -0.25, 0.4}},
        {"vacuum", {1.0, -5.0, 0.4}, {1.0, 5.0, 0.4}},
        {"asymmetric", {0.3, 0.7, 2.5}, {4.0, -1.3, 0.02}},
    };
    return cases;
}

// Deterministic log-uniform positive states: rho in [1e-4, 1e4], p in [1e-6, 1e6], |u| in
// [1e-3, 1e3] of either sign.
inline Primitive random_state(std::uint64_t seed, std::uint64_t n) {
    using riemann::uniform_from_counter;
    const double rho = std::pow(10.0, -4.0 + 8.0 * uniform_from_counter(seed, 3 * n));
    const double p = std::pow(10.0, -6.0 + 12.0 * uniform_from_counter(seed, 3 * n + 1));
    const double q = uniform_from_counter(seed, 3 * n + 2);
    const double u = (q < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -3.0 + 12.0 * std::abs(q - 0.5));
    return {rho, u, p};
}

// Mirror symmetry, bitwise: the problem (L, R) seen from the other side is (R', L') with the
// velocities negated, so its star state, star densities and samples are mirror images. Bitwise
// only without FP contraction (-ffp-contract=off on FMA targets; see primitive.hpp).
// `also(a, b)` adds the checks of a solver's own quantities (wave speeds, vacuum).
template <class Solution, class Also>
void check_mirror_symmetry(const std::vector<RiemannCase>& cases, double gamma, Also&& also) {
    using riemann::mirrored;
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const Solution a(c.L, c.R, gamma);
        const Solution b(mirrored(c.R), mirrored(c.L), gamma);
        CHECK(a.star().p == b.star().p);
        CHECK(a.star().u == -b.star().u);
        CHECK(a.rho_star_left() == b.rho_star_right());
        CHECK(a.rho_star_right() == b.rho_star_left());
        also(a, b);
        for (int k = 0; k <= 2000; ++k) {
            const double xi = -30.0 + 60.0 * k / 2000.0;
            if (xi == a.star().u) continue;  // on the contact each side returns its own star density
            CHECK(same(a.sample(xi), mirrored(b.sample(-xi))));
        }
    }
}

}  // namespace rsph::test
