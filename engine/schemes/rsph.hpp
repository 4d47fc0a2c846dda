#pragma once
// RSPH, Section 3: the pair's (approximate) Riemann solution at time dt, sampled at
// eps |x_a - x_b| / 2 from the pair midpoint (Sec. 3.2), i.e. at x/t = eps r / (2 dt).
// eps is the same for every pair of a step and the sample is taken in the frame moving with the
// midpoint, so the scheme is Galilean invariant.
#include "riemann/primitive.hpp"
#include "riemann/solver.hpp"
#include "schemes/pair_value.hpp"

namespace rsph {

inline riemann::StarState rsph_sampled_state(riemann::Primitive L, riemann::Primitive R, const riemann::WaveInputs& wl,
                                             const riemann::WaveInputs& wr, double gamma, riemann::SolverKind solver,
                                             double r, double dt, double eps) {
    const double ubar = 0.5 * (L.u + R.u);
    L.u -= ubar;
    R.u -= ubar;
    const double xi = eps * r / (2.0 * dt);
    const riemann::StarState w = riemann::sample_pu(solver, L, R, wl, wr, gamma, xi);
    return {w.p, w.u + ubar};
}

// The RSPH pair function: L = left = b, R = right = a, r = |x_ab|, the step's dt and eps.
template <class Kernel>
PairValue rsph_pair(const riemann::Primitive& L, const riemann::Primitive& R, const riemann::WaveInputs& wl,
                    const riemann::WaveInputs& wr, const KernelTerm& kl, const KernelTerm& kr, double r, double gamma,
                    riemann::SolverKind solver, double dt, double eps) {
    return godunov_pair_value<Kernel>(rsph_sampled_state(L, R, wl, wr, gamma, solver, r, dt, eps), r, kl, kr);
}

}  // namespace rsph
