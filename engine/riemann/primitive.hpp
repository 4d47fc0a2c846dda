#pragma once
// States of the local 1D Riemann problem of a particle pair (paper sec. 3.1, eqs. 26-33):
// everything is projected on the pair axis, so a state is (rho, u, p) with u the axial velocity.
#include <cmath>

namespace rsph::riemann {

// 1D primitive state along the pair axis. Inputs to the solvers must have rho > 0 and p > 0.
struct Primitive {
    double rho;
    double u;
    double p;
};

// Pressure and velocity of the star region (the only quantities eqs. 23-24 need).
struct StarState {
    double p;
    double u;
};

// Ideal-gas sound speed c = sqrt(gamma p / rho).
inline double sound_speed(const Primitive& w, double gamma) { return std::sqrt(gamma * w.p / w.rho); }

// The same state seen from the mirrored axis (x -> -x): only the velocity changes sign.
//
// The solvers are written so that (L, R) and (R', L') = (mirrored(R), mirrored(L)) give bitwise the
// same p* and the negated u*. That relies on IEEE round-to-nearest being sign-symmetric and on
// commutative sums; it assumes the compiler does not contract a*b + c into an FMA, which fuses one
// product of a symmetric pair but not the other (GCC and Clang do so when the target has FMA, e.g.
// -march=native or aarch64). Build with -ffp-contract=off where bitwise symmetry is required.
inline Primitive mirrored(const Primitive& w) { return {w.rho, -w.u, w.p}; }

}  // namespace rsph::riemann
