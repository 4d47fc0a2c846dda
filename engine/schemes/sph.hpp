#pragma once
// Standard SPH pair interaction, eqs. (10)-(11) with Monaghan's viscosity, eqs. (17)-(18).
// Pure functions of one pair; callers pass the pair in canonical order so both particles of the
// pair get bitwise the same coefficient.
#include "schemes/scheme_config.hpp"

namespace rsph {

struct SphSide {
    double rho, p, c, h;
};

// eqs. (17)-(18) with h = (h_a + h_b)/2. `vx` = v_ab . x_ab, `r2` = |x_ab|^2 (both symmetric).
inline double monaghan_viscosity(const SphSide& a, const SphSide& b, double vx, double r2,
                                 const SphParams& prm) {
    if (vx >= 0.0) return 0.0;
    const double h = 0.5 * (a.h + b.h);
    const double mu = h * vx / (r2 + prm.eta * prm.eta * h * h);
    const double c = 0.5 * (a.c + b.c);
    const double rho = 0.5 * (a.rho + b.rho);
    return (-prm.alpha * mu * c + prm.beta * mu * mu) / rho;
}

// The symmetric factor of eq. (10): (p_a/rho_a^2 + p_b/rho_b^2 + Pi_ab) dW/dr(r, h_ab), with
// `dw` = dW/dr(r, (h_a + h_b)/2). Acceleration of a: -m_b * coefficient * x_ab/r.
inline double sph_pair_coefficient(const SphSide& a, const SphSide& b, double pi, double dw) {
    return (a.p / (a.rho * a.rho) + b.p / (b.rho * b.rho) + pi) * dw;
}

// Energy rate factor of particle a for one pair, to be multiplied by m_b v_ab . x_ab / r.
//   symmetric (eq. 11):  0.5 (p_a/rho_a^2 + p_b/rho_b^2 + Pi_ab) dW/dr
//   own_pressure:        (p_a/rho_a^2 + Pi_ab/2) dW/dr  (Monaghan 1992). Both conserve total energy;
// the second cools a particle only through its own pressure, so e stays positive where a huge
// pressure jump meets a cold gas (Test 6), where eq. (11) drives the cold side negative.
inline double sph_energy_factor(const SphSide& a, const SphSide& b, double pi, double dw, SphEnergyForm form) {
    if (form == SphEnergyForm::symmetric) return 0.5 * sph_pair_coefficient(a, b, pi, dw);
    return (a.p / (a.rho * a.rho) + 0.5 * pi) * dw;
}

}  // namespace rsph
