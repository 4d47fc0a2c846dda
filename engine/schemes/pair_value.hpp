#pragma once
// What one pair contributes: the output of every scheme's pair function (sph_pair, gsph_pair,
// gsph2_pair, rsph_pair in schemes/), a pure function of the two states and the geometry, taken
// in canonical order (left = b = lower ID, right = a, axis from b to a, eq. 26) so that both
// particles of a pair get bitwise the same numbers and momentum is conserved to round-off.
//   acceleration of the right particle: -m_left coef axis; of the left one: +m_right coef axis
//   energy rate: the scheme's energy term of this value (sph_energy_term, godunov_energy_term)
#include "riemann/primitive.hpp"

namespace rsph {

struct PairValue {
    double coef;       // eq. (10) / eq. (23): the pair's acceleration factor
    double ustar;      // v* . axis (GSPH, RSPH)
    double viscosity;  // Pi_ab (SPH)
    double dw;         // dW/dr(r, (h_a + h_b)/2) (SPH)
};

// Per-particle factors of eq. (23)'s kernel term, grad W(h)/rho^2 = Kernel::dw_dr(r, inv_h, k) x/r,
// computed once per particle so that the pair function does no division for it.
struct KernelTerm {
    double inv_h;
    double k;  // gradient_scale * Kernel::grad_factor(h) / rho^2
};

template <class Kernel>
KernelTerm kernel_term(double h, double rho, double gradient_scale) {
    return {1.0 / h, gradient_scale * Kernel::grad_factor(h) / (rho * rho)};
}

// eqs. (23)-(24) for a pair's star state: p* [grad W(h_a)/rho_a^2 + grad W(h_b)/rho_b^2] and u*.
template <class Kernel>
PairValue godunov_pair_value(const riemann::StarState& s, double r, const KernelTerm& left, const KernelTerm& right) {
    const double g = Kernel::dw_dr(r, right.inv_h, right.k) + Kernel::dw_dr(r, left.inv_h, left.k);
    return {s.p * g, s.u, 0.0, 0.0};
}

// eq. (24), one pair's term of de_i/dt: -m_j p* g sign (u* - x*_i . axis), x*_i the particle's
// time-centred velocity (eq. 25); sign = +1 where i is the right particle of the pair.
inline double godunov_energy_term(const PairValue& v, double m_j, double sign, double vstar_axis) {
    return -(m_j * v.coef * sign * (v.ustar - vstar_axis));
}

}  // namespace rsph
