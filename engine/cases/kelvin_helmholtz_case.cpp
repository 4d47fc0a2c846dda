// Kelvin-Helmholtz instability as McNally, Lyra & Passy (2012, ApJS 201, 18, Sec. 3) set it up:
// the periodic unit square, gamma = 5/3, P = 2.5, a band of density rho_2 = 2 moving at
// U_2 = -0.5 for 0.25 < y < 0.75 in gas of rho_1 = 1 moving at U_1 = +0.5, both smoothed by
// exponential ramps of width L = 0.025 (their eq. 1-4), and the seed v_y = 0.01 sin(4 pi x).
// Particles sit on a uniform lattice with unequal masses m = rho(x) dx^2, so the ramps are
// resolved in mass rather than in spacing. cases/kelvin_helmholtz.py measures the mode amplitude
// M(t) from the snapshots with McNally et al.'s s, c, d sums (their eq. 6-9).
#include <cmath>
#include <numbers>

#include "cases/lattice_case.hpp"

namespace rsph {

namespace {

const io::Schema& kh_schema() {
    static const io::Schema schema = lattice_schema("kelvin_helmholtz", "64", "2", "final time");
    return schema;
}

LatticeState kh_state(const Vec<2>& x) {
    constexpr double rho1 = 1.0, rho2 = 2.0, u1 = 0.5, u2 = -0.5, L = 0.025;
    constexpr double rhom = 0.5 * (rho1 - rho2), um = 0.5 * (u1 - u2);
    const double y = x[1];
    LatticeState s;
    s.p = 2.5;
    double vx = 0.0;
    if (y < 0.25) {
        const double f = std::exp((y - 0.25) / L);
        s.rho = rho1 - rhom * f;
        vx = u1 - um * f;
    } else if (y < 0.5) {
        const double f = std::exp((0.25 - y) / L);
        s.rho = rho2 + rhom * f;
        vx = u2 + um * f;
    } else if (y < 0.75) {
        const double f = std::exp((y - 0.75) / L);
        s.rho = rho2 + rhom * f;
        vx = u2 + um * f;
    } else {
        const double f = std::exp((0.75 - y) / L);
        s.rho = rho1 - rhom * f;
        vx = u1 - um * f;
    }
    s.v = {vx, 0.01 * std::sin(4.0 * std::numbers::pi * x[0]), 0.0};
    return s;
}

LatticeProblem<2> kh_problem(const io::Params& p) {
    LatticeProblem<2> pr;
    pr.name = "kelvin_helmholtz";
    pr.box.periodic = {true, true};
    pr.cells = p.integer("n");
    pr.state = kh_state;
    return pr;
}

}  // namespace

CaseEntry kelvin_helmholtz_case() {
    return {"kelvin_helmholtz",
            "2D Kelvin-Helmholtz instability of McNally, Lyra & Passy (2012): mode amplitude M(t) (cases/kelvin_helmholtz.py)",
            &kh_schema,
            [](const io::Params& p) { return lattice_estimate(p, 2, 1.0, std::sqrt(p.real("gamma") * 2.5), 0.5); },
            [](const io::Params& p, const RunOptions& opt) { return run_lattice(kh_problem(p), kh_schema(), p, opt); },
            {}};
}

}  // namespace rsph
