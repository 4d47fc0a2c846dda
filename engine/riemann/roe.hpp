#pragma once
// Roe-averaged linearised Riemann solver in primitive variables (Roe 1981; Toro ch. 11, with the
// primitive-variable linearisation (PVRS) of Toro ch. 9 evaluated at the Roe averages): three waves
// u~ - c~, u*, u~ + c~ separate constant states.
//
// Positivity (a linearisation knows nothing about it, so we impose it):
//  * p* < 0 (strong rarefactions, e.g. Toro's test 2) is clamped to p* = 0; vacuum() reports it.
//  * rho*_K = rho_K + (p* - p_K)/c~^2 goes negative when p_K - p* > rho_K c~^2 (a hot light side
//    next to a cold dense one drags c~ far below c_K). Where it falls below
//    min_density_fraction * rho_K (necessarily p* < p_K) the isentrope rho_K (p*/p_K)^(1/gamma),
//    the exact density behind a rarefaction to p* (Toro eq. 4.53), is used instead, floored at
//    min_density_fraction * rho_K for p* = 0. The engine's GSPH/RSPH forces use only (p*, u*);
//    this only keeps sampled states physical (rho > 0).
//  * With a large pressure jump u* can leave [u~ - c~, u~ + c~]. The outer waves then win: the
//    star state fills (u~ - c~, u~ + c~) and the contact only decides which side's star density
//    is returned there. Star p and u are the same on both sides, so star() is unaffected.
//
// Mirror symmetry: every formula is a symmetric average or a difference that flips sign exactly
// under (L, R, u) -> (R, L, -u), so the mirrored problem gives bitwise the same p* and -u*
// (given no FP contraction, see primitive.hpp).
#include <algorithm>
#include <cmath>

#include "riemann/primitive.hpp"

namespace rsph::riemann {

// Roe averages (Toro eq. 11.60): rho~ = sqrt(rho_L rho_R), u~ and H~ weighted by sqrt(rho).
struct RoeAverage {
    double rho;
    double u;
    double c2;  // c~^2 = (gamma - 1)(H~ - u~^2/2)
    double c;
};

// c~^2 is evaluated through the identity
//   (gamma-1)(H~ - u~^2/2) = (sL cL^2 + sR cR^2)/(sL + sR) + (gamma-1)/2 sL sR/(sL + sR)^2 (uR - uL)^2,
// (sK = sqrt(rho_K)): algebraically the same, but free of the cancellation in H~ - u~^2/2, always
// positive, and Galilean invariant to round-off.
// Per-state inputs of the wave-speed estimates: sqrt(rho), c^2 = gamma p / rho and c. A particle
// takes part in ~80 pairs, so the pair loops compute these once per particle (same expressions,
// hence bitwise the same results as computing them per pair).
struct WaveInputs {
    double sqrt_rho;
    double c2;
    double c;
};

inline WaveInputs wave_inputs(const Primitive& w, double gamma) {
    const double c2 = gamma * w.p / w.rho;
    return {std::sqrt(w.rho), c2, std::sqrt(c2)};
}

inline RoeAverage roe_average(const Primitive& L, const Primitive& R, const WaveInputs& wl, const WaveInputs& wr,
                              double gamma) {
    const double sl = wl.sqrt_rho;
    const double sr = wr.sqrt_rho;
    const double s = sl + sr;
    const double du = R.u - L.u;
    const double c2 = (sl * wl.c2 + sr * wr.c2) / s + 0.5 * (gamma - 1.0) * (sl * sr / (s * s)) * (du * du);
    return {sl * sr, (sl * L.u + sr * R.u) / s, c2, std::sqrt(c2)};
}

inline RoeAverage roe_average(const Primitive& L, const Primitive& R, double gamma) {
    return roe_average(L, R, wave_inputs(L, gamma), wave_inputs(R, gamma), gamma);
}

class RoeSolution {
public:
    static constexpr double min_density_fraction = 1e-6;

    RoeSolution(const Primitive& L, const Primitive& R, double gamma) : L_(L), R_(R), avg_(roe_average(L, R, gamma)) {
        const double z = avg_.rho * avg_.c;  // acoustic impedance of the linearised problem
        // Star state of the linearised system: the PVRS of Toro ch. 9 with rho~ c~ as impedance.
        const double p_lin = 0.5 * (L.p + R.p) - 0.5 * (z * (R.u - L.u));
        u_ = 0.5 * (L.u + R.u) - (R.p - L.p) / (2.0 * z);
        clamped_ = !(p_lin > 0.0);
        p_ = clamped_ ? 0.0 : p_lin;
        s_l_ = avg_.u - avg_.c;
        s_r_ = avg_.u + avg_.c;
        rho_l_ = star_density(L, gamma);
        rho_r_ = star_density(R, gamma);
    }

    StarState star() const { return {p_, u_}; }
    // True where the linearised p* was <= 0 and clamped to 0 (the linear analogue of a vacuum).
    bool vacuum() const { return clamped_; }
    double S_L() const { return s_l_; }  // u~ - c~
    double S_M() const { return u_; }    // contact, placed at u*
    double S_R() const { return s_r_; }  // u~ + c~
    double rho_star_left() const { return rho_l_; }
    double rho_star_right() const { return rho_r_; }
    const RoeAverage& average() const { return avg_; }

    Primitive sample(double xi) const {
        if (xi <= s_l_) return L_;
        if (xi >= s_r_) return R_;
        return {xi <= u_ ? rho_l_ : rho_r_, u_, p_};
    }

private:
    // Linearised Hugoniot/isentrope d rho = d p / c~^2, with the fallback of the header comment.
    double star_density(const Primitive& k, double gamma) const {
        const double min_rho = min_density_fraction * k.rho;
        const double linear = k.rho + (p_ - k.p) / avg_.c2;
        if (linear > min_rho) return linear;
        return std::max(k.rho * std::pow(p_ / k.p, 1.0 / gamma), min_rho);
    }

    Primitive L_, R_;
    RoeAverage avg_;
    bool clamped_ = false;
    double p_ = 0.0, u_ = 0.0;
    double s_l_ = 0.0, s_r_ = 0.0;
    double rho_l_ = 0.0, rho_r_ = 0.0;
};

}  // namespace rsph::riemann
