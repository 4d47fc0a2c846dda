#pragma once
// HLLC approximate Riemann solver (Toro, Spruce & Speares 1994; the formulation of Luo, Baum &
// Loehner 2004 that the paper adopts, sec. 3.3): waves S_L < S_M < S_R bound two constant star
// states with common pressure p* and velocity u* = S_M; only rho jumps across the contact.
//
// This solver returns the STAR STATE (p*, u*) derived from the wave model itself, never a ratio of
// HLLC fluxes.
//
// Positivity:
//  * Wave speeds are Einfeldt's (1988) Roe-averaged estimates (Toro sec. 10.5.1),
//    S_L = min(u_L - c_L, u~ - c~), S_R = max(u_R + c_R, u~ + c~). With them the HLLC star
//    states are positive (Batten et al. 1997), i.e. S_L < S_M < S_R and the star densities
//    rho*_K = rho_K (S_K - u_K)/(S_K - S_M) are > 0 (a 2e5-state random sweep over 12 decades
//    agrees). A clamp of S_M into the open interval stays as a safeguard against round-off.
//  * The p* of eq. (10.36) is not positive in strong rarefactions (Toro test 2 gives p* = -1.1):
//    the HLLC star *energy*, from which fluxes are built, stays positive there, but the pressure
//    the SPH force uses does not. It is clamped to p* = 0 (no pair force, as for a true vacuum);
//    vacuum() reports it. S_M and the star densities do not depend on p* and are kept.
//
// Mirror symmetry: S_M and p* are written in forms symmetric under (L, R, u) -> (R, L, -u), so the
// mirrored problem gives bitwise the same p* and -u* (given no FP contraction, see primitive.hpp);
// for a pure contact (u_L = u_R, p_L = p_R) they return u and p bitwise.
#include <algorithm>
#include <cmath>

#include "riemann/primitive.hpp"
#include "riemann/roe.hpp"

namespace rsph::riemann {

class HllcSolution {
public:
    HllcSolution(const Primitive& L, const Primitive& R, double gamma)
        : HllcSolution(L, R, wave_inputs(L, gamma), wave_inputs(R, gamma), gamma) {}

    // With the per-state inputs precomputed (bitwise the same solution).
    HllcSolution(const Primitive& L, const Primitive& R, const WaveInputs& wl, const WaveInputs& wr, double gamma)
        : L_(L), R_(R) {
        const RoeAverage avg = roe_average(L, R, wl, wr, gamma);
        const double cl = wl.c;
        const double cr = wr.c;
        s_l_ = std::min(L.u - cl, avg.u - avg.c);
        s_r_ = std::max(R.u + cr, avg.u + avg.c);

        // Mass fluxes through the outer waves, m_L < 0 < m_R.
        const double ml = L.rho * (s_l_ - L.u);
        const double mr = R.rho * (s_r_ - R.u);
        // Toro eq. (10.37), S_M = (p_R - p_L + m_L u_L - m_R u_R)/(m_L - m_R), rewritten around the
        // mean velocity using m_L u_L - m_R u_R = (m_L - m_R)(u_L + u_R)/2 + (m_L + m_R)(u_L - u_R)/2.
        double sm = 0.5 * (L.u + R.u) + ((R.p - L.p) + 0.5 * (ml + mr) * (L.u - R.u)) / (ml - mr);
        const double margin = 1e-12 * (s_r_ - s_l_);  // S_R - S_L >= 2 c~ > 0
        if (!(sm > s_l_ + margin)) sm = s_l_ + margin;
        if (!(sm < s_r_ - margin)) sm = s_r_ - margin;
        s_m_ = sm;

        // Toro eq. (10.36) from either side, p* = p_K + m_K (S_M - u_K); the two agree exactly in
        // exact arithmetic, and their mean is mirror-symmetric.
        const double p_hllc = 0.5 * ((L.p + ml * (sm - L.u)) + (R.p + mr * (sm - R.u)));
        clamped_ = !(p_hllc > 0.0);
        p_ = clamped_ ? 0.0 : p_hllc;
        m_l_ = ml;
        m_r_ = mr;
    }

    StarState star() const { return {p_, s_m_}; }
    // True where the HLLC p* was <= 0 and clamped to 0 (the approximate analogue of a vacuum).
    bool vacuum() const { return clamped_; }
    double S_L() const { return s_l_; }
    double S_M() const { return s_m_; }
    double S_R() const { return s_r_; }
    // rho_L (S_L - u_L)/(S_L - S_M): mass conservation across S_L (and likewise across S_R).
    double rho_star_left() const { return m_l_ / (s_l_ - s_m_); }
    double rho_star_right() const { return m_r_ / (s_r_ - s_m_); }

    Primitive sample(double xi) const {
        if (xi <= s_l_) return L_;
        if (xi >= s_r_) return R_;
        return {xi <= s_m_ ? rho_star_left() : rho_star_right(), s_m_, p_};
    }
    // Pressure and velocity only of sample(xi) (what the pair forces use; no star density).
    StarState sample_pu(double xi) const {
        if (xi <= s_l_) return {L_.p, L_.u};
        if (xi >= s_r_) return {R_.p, R_.u};
        return {p_, s_m_};
    }

private:
    Primitive L_, R_;
    bool clamped_ = false;
    double s_l_ = 0.0, s_m_ = 0.0, s_r_ = 0.0;
    double p_ = 0.0;
    double m_l_ = 0.0, m_r_ = 0.0;  // mass fluxes through S_L and S_R
};

}  // namespace rsph::riemann
