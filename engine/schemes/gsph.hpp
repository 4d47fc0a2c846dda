#pragma once
// Godunov SPH (Inutsuka 2002), eqs. (23)-(33): the pair's p*, v* are the star state of the 1D
// Riemann problem along the pair axis with left = b, right = a.
//
// The problem is solved in the frame moving with the pair midpoint, u_bar = (u_L + u_R)/2, and
// the result shifted back: a uniform boost then changes the answer only by the boost.
#include <algorithm>
#include <cmath>

#include "riemann/primitive.hpp"
#include "riemann/solver.hpp"
#include "schemes/pair_value.hpp"

namespace rsph {

inline riemann::StarState gsph_star_state(riemann::Primitive L, riemann::Primitive R, const riemann::WaveInputs& wl,
                                          const riemann::WaveInputs& wr, double gamma, riemann::SolverKind solver) {
    const double ubar = 0.5 * (L.u + R.u);
    L.u -= ubar;
    R.u -= ubar;
    riemann::StarState s = riemann::star_state(solver, L, R, wl, wr, gamma);
    s.u += ubar;
    return s;
}

inline riemann::StarState gsph_star_state(riemann::Primitive L, riemann::Primitive R, double gamma,
                                          riemann::SolverKind solver) {
    return gsph_star_state(L, R, riemann::wave_inputs(L, gamma), riemann::wave_inputs(R, gamma), gamma, solver);
}

// Monotonicity limiter for the piecewise-linear states (GSPH order 2): the particle's own slope
// along the pair axis, but never of the opposite sign to, or steeper than, the pair difference
// `delta` = (f_a - f_b)/r. With it the interface states stay between the two particle values.
inline double limited_slope(double slope, double delta) {
    if (slope * delta <= 0.0) return 0.0;
    return std::abs(slope) < std::abs(delta) ? slope : delta;
}

// Slopes (d rho/ds, d u/ds, d p/ds) of one particle along the pair axis.
struct AxisSlopes {
    double rho, u, p;
};

// Piecewise-linear interface states at the pair midpoint: left = b + slope_b r/2,
// right = a - slope_a r/2, with both slopes limited against the pair difference.
inline void linear_interface_states(riemann::Primitive& L, riemann::Primitive& R, const AxisSlopes& sL,
                                    const AxisSlopes& sR, double r) {
    const double half = 0.5 * r;
    const double drho = (R.rho - L.rho) / r, du = (R.u - L.u) / r, dp = (R.p - L.p) / r;
    const riemann::Primitive l = L, rr = R;
    L.rho = l.rho + limited_slope(sL.rho, drho) * half;
    L.u = l.u + limited_slope(sL.u, du) * half;
    L.p = l.p + limited_slope(sL.p, dp) * half;
    R.rho = rr.rho - limited_slope(sR.rho, drho) * half;
    R.u = rr.u - limited_slope(sR.u, du) * half;
    R.p = rr.p - limited_slope(sR.p, dp) * half;
}

// The GSPH pair functions: order 1 from the particle states (with their wave inputs), order 2 from
// the interface states of their limited slopes; L = left = b, R = right = a, r = |x_ab|.
template <class Kernel>
PairValue gsph_pair(const riemann::Primitive& L, const riemann::Primitive& R, const riemann::WaveInputs& wl,
                    const riemann::WaveInputs& wr, const KernelTerm& kl, const KernelTerm& kr, double r, double gamma,
                    riemann::SolverKind solver) {
    return godunov_pair_value<Kernel>(gsph_star_state(L, R, wl, wr, gamma, solver), r, kl, kr);
}

template <class Kernel>
PairValue gsph2_pair(riemann::Primitive L, riemann::Primitive R, const AxisSlopes& sl, const AxisSlopes& sr,
                     const KernelTerm& kl, const KernelTerm& kr, double r, double gamma, riemann::SolverKind solver) {
    linear_interface_states(L, R, sl, sr, r);
    return godunov_pair_value<Kernel>(gsph_star_state(L, R, gamma, solver), r, kl, kr);
}

}  // namespace rsph
