#pragma once
// Standard SPH pair interaction, eqs. (10)-(11) with Monaghan's viscosity, eqs. (17)-(18).
// Pure functions of one pair; callers pass the pair in canonical order so both particles of the
// pair get bitwise the same coefficient (schemes/pair_value.hpp).
#include "schemes/pair_value.hpp"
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

// The SPH pair function: a = right, b = left, vx = v_ab . x_ab, r = |x_ab|.
template <class Kernel>
PairValue sph_pair(const SphSide& a, const SphSide& b, double vx, double r, const SphParams& prm, double gradient_scale) {
    const double pi = monaghan_viscosity(a, b, vx, r * r, prm);
    const double dw = Kernel::dw_dr(r, 0.5 * (a.h + b.h)) * gradient_scale;
    return {sph_pair_coefficient(a, b, pi, dw), 0.0, pi, dw};
}

// One pair's term of de_i/dt, eq. (11): m_j sign (v_i - v_j) . axis times
//   symmetric:    0.5 (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) dW/dr  (half the pair coefficient)
//   own_pressure: (p_i/rho_i^2 + Pi_ij/2) dW/dr (Monaghan 1992), `own` = p_i/rho_i^2.
// Both conserve total energy; the second cools a particle only through its own pressure, so e
// stays positive where a huge pressure jump meets a cold gas (Test 6), where eq. (11) drives the
// cold side negative.
inline double sph_energy_term(const PairValue& v, double m_j, double sign, double vij_axis, double own,
                              SphEnergyForm form) {
    const double factor = form == SphEnergyForm::symmetric ? 0.5 * v.coef : (own + 0.5 * v.viscosity) * v.dw;
    return m_j * sign * vij_axis * factor;
}

}  // namespace rsph
