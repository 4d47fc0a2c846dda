#pragma once
// Exact solution of the 1D Riemann problem for the ideal-gas Euler equations (Toro ch. 4).
//
// Mirror symmetry by construction: the right side is handled as a mirrored left side (u -> -u,
// xi -> -xi) by the very same code, and the two sides only ever meet in commutative sums. So the
// problem (L, R) and its mirror (R', L') give bitwise the same p*, a negated u*, and mirrored
// samples (up to the choice of side exactly on the contact, xi == u*, where only rho differs),
// given no FP contraction (see primitive.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "riemann/primitive.hpp"

namespace rsph::riemann {

namespace detail {

// Ratios of gamma that recur in Toro ch. 4 (his G1..G8).
struct GasRatios {
    double gamma;
    double gm1;        // gamma - 1
    double gp1;        // gamma + 1
    double z;          // (gamma - 1) / (2 gamma): exponent of the isentrope in terms of c
    double two_gm1;    // 2 / (gamma - 1)
    double two_gp1;    // 2 / (gamma + 1)
    double gm1_gp1;    // (gamma - 1) / (gamma + 1)

    explicit GasRatios(double g)
        : gamma(g), gm1(g - 1.0), gp1(g + 1.0), z((g - 1.0) / (2.0 * g)), two_gm1(2.0 / (g - 1.0)),
          two_gp1(2.0 / (g + 1.0)), gm1_gp1((g - 1.0) / (g + 1.0)) {}
};

// One side of the problem, seen as a *left* state (the right side is stored mirrored).
struct Side {
    double rho, u, p, c;
};

inline Side make_side(const Primitive& w, double gamma) { return {w.rho, w.u, w.p, sound_speed(w, gamma)}; }

struct FunctionValue {
    double f;
    double df;
};

// f_K(p) and f_K'(p): velocity jump across the K-wave as a function of the star pressure.
// Shock branch Toro eq. (4.6)/(4.8), rarefaction branch (4.7); derivatives eq. (4.37).
inline FunctionValue pressure_function(double p, const Side& k, const GasRatios& g) {
    if (p > k.p) {
        const double a = g.two_gp1 / k.rho;
        const double b = g.gm1_gp1 * k.p;
        const double q = std::sqrt(a / (b + p));
        return {(p - k.p) * q, q * (1.0 - 0.5 * (p - k.p) / (b + p))};
    }
    const double r = p / k.p;
    const double rz = std::pow(r, g.z);
    // df = (1 / (rho c)) (p/p_K)^(-(gamma+1)/(2 gamma)), written as r^z / (rho c r) to share pow().
    return {g.two_gm1 * k.c * (rz - 1.0), rz / (k.rho * k.c * r)};
}

// Initial guess by the adaptive PVRS / TRRS / TSRS choice of Toro sec. 4.3.2 (his GUESSP with
// Quser = 2, cf. sec. 9.5), written in forms symmetric in L and R. Returns a value > 0 when the data
// generate no vacuum (the TRRS numerator is then > 0).
inline double initial_guess(const Side& l, const Side& r, double du, const GasRatios& g) {
    const double p_min = std::min(l.p, r.p);
    const double p_max = std::max(l.p, r.p);
    // PVRS, Toro eq. (4.47).
    const double p_pv = std::max(0.0, 0.5 * (l.p + r.p) - 0.125 * du * (l.rho + r.rho) * (l.c + r.c));
    double guess;
    if (p_max <= 2.0 * p_min && p_min <= p_pv && p_pv <= p_max) {
        guess = p_pv;  // smooth, weak interaction: the linearisation is accurate
    } else if (p_pv < p_min) {
        // Two rarefactions expected: TRRS is then exact, Toro eq. (4.46).
        const double num = (l.c + r.c) - 0.5 * g.gm1 * du;
        const double den = l.c / std::pow(l.p, g.z) + r.c / std::pow(r.p, g.z);
        guess = std::pow(num / den, 1.0 / g.z);
    } else {
        // Two shocks expected: TSRS with the PVRS value as the linearisation point, Toro eq. (4.48).
        const double gl = std::sqrt((g.two_gp1 / l.rho) / (p_pv + g.gm1_gp1 * l.p));
        const double gr = std::sqrt((g.two_gp1 / r.rho) / (p_pv + g.gm1_gp1 * r.p));
        guess = (gl * l.p + gr * r.p - du) / (gl + gr);
        if (!(guess > 0.0)) guess = p_pv;  // TSRS can undershoot; p_pv >= p_min > 0 on this branch
    }
    if (!std::isfinite(guess)) guess = p_max;  // overflow with extreme data: any start is safe
    if (!(guess > 0.0)) {
        // Only an underflowed TRRS value (two rarefactions, p* below ~1e-308) gets here; TRRS is
        // exact for two rarefactions, so the root is this close to 0 anyway.
        guess = std::numeric_limits<double>::denorm_min();
    }
    return guess;
}

// State of the left half (xi <= contact) of a problem whose left state is `k`, star pressure
// `ps`, contact speed `us`; Toro sec. 4.5 (eqs. 4.50-4.56) and sec. 4.6 for the vacuum case.
inline Primitive sample_left_half(const Side& k, const GasRatios& g, double ps, double us, double rho_star,
                                  bool vacuum, double xi) {
    if (ps > k.p) {
        // Left shock, speed Toro eq. (4.52).
        const double s = k.u - k.c * std::sqrt(0.5 * g.gp1 / g.gamma * (ps / k.p) + g.z);
        return xi <= s ? Primitive{k.rho, k.u, k.p} : Primitive{rho_star, us, ps};
    }
    // Left rarefaction: head and tail speeds, Toro eq. (4.55); a fan into vacuum ends at the
    // front u_K + 2 c_K/(gamma-1) (Toro sec. 4.6).
    const double head = k.u - k.c;
    if (xi <= head) return {k.rho, k.u, k.p};
    const double tail = vacuum ? k.u + g.two_gm1 * k.c : us - k.c * std::pow(ps / k.p, g.z);
    if (xi >= tail) {
        // Beyond the fan: the star state, or vacuum, where u = xi keeps u continuous with the fan tail.
        return vacuum ? Primitive{0.0, xi, 0.0} : Primitive{rho_star, us, ps};
    }
    // Inside the fan, Toro eq. (4.56). The bracket is c/c_K; clamp its round-off below 0 near a
    // vacuum tail, where pow() of a negative base would give NaN.
    const double bracket = std::max(0.0, g.two_gp1 + g.gm1_gp1 / k.c * (k.u - xi));
    return {k.rho * std::pow(bracket, g.two_gm1), g.two_gp1 * (k.c + 0.5 * g.gm1 * k.u + xi),
            k.p * std::pow(bracket, g.gamma * g.two_gm1)};
}

// Density behind the K-wave: shock Toro eq. (4.50), rarefaction (isentrope) eq. (4.53).
inline double star_density(const Side& k, const GasRatios& g, double ps) {
    const double r = ps / k.p;
    if (ps > k.p) return k.rho * (r + g.gm1_gp1) / (g.gm1_gp1 * r + 1.0);
    return k.rho * std::pow(r, 1.0 / g.gamma);
}

}  // namespace detail

class ExactSolution {
public:
    ExactSolution(const Primitive& L, const Primitive& R, double gamma)
        : g_(gamma), l_(detail::make_side(L, gamma)), r_(detail::make_side(mirrored(R), gamma)) {
        const double du = R.u - L.u;
        // Pressure positivity condition, Toro eq. (4.40): f(0) >= 0 means the two rarefactions
        // cannot be joined at a positive pressure, so a vacuum opens (Toro sec. 4.6).
        const double f0 = (-g_.two_gm1 * l_.c + -g_.two_gm1 * r_.c) + du;
        if (f0 >= 0.0) {
            vacuum_ = true;
            p_ = 0.0;
            // No star region: report the middle of the vacuum, between the fronts of Toro sec. 4.6,
            // u*_L = u_L + 2 c_L/(gamma-1) and u*_R = u_R - 2 c_R/(gamma-1). p* = 0 makes the
            // GSPH force and work of eqs. (23)-(24) vanish whatever this value is.
            u_ = 0.5 * ((l_.u + g_.two_gm1 * l_.c) - (r_.u + g_.two_gm1 * r_.c));
            rho_l_ = 0.0;
            rho_r_ = 0.0;
            return;
        }
        p_ = solve_pressure(du);
        const double fl = detail::pressure_function(p_, l_, g_).f;
        const double fr = detail::pressure_function(p_, r_, g_).f;
        u_ = 0.5 * (L.u + R.u) + 0.5 * (fr - fl);  // Toro eq. (4.9)
        rho_l_ = detail::star_density(l_, g_, p_);
        rho_r_ = detail::star_density(r_, g_, p_);
    }

    StarState star() const { return {p_, u_}; }
    bool vacuum() const { return vacuum_; }
    double rho_star_left() const { return rho_l_; }
    double rho_star_right() const { return rho_r_; }

    // Solution at xi = x/t. Left of (or on) the contact the left half is sampled; right of it the
    // mirrored problem's left half at -xi, mirrored back.
    Primitive sample(double xi) const {
        if (xi <= u_) return detail::sample_left_half(l_, g_, p_, u_, rho_l_, vacuum_, xi);
        return mirrored(detail::sample_left_half(r_, g_, p_, -u_, rho_r_, vacuum_, -xi));
    }

private:
    // Newton-Raphson on f(p) = f_L(p) + f_R(p) + du = 0 (Toro eq. 4.5, sec. 4.3.2), safeguarded by a
    // bracket: f is monotone increasing and concave, f(0) < 0 here, so lo/hi keep the root and a
    // step leaving (lo, hi) is replaced by bisection. Stops at a relative change below 1e-14
    // (Toro's CHA criterion) or when f is zero to round-off.
    double solve_pressure(double du) const {
        constexpr double tol = 1e-14;
        constexpr double eps = std::numeric_limits<double>::epsilon();
        constexpr int max_iter = 200;
        double lo = 0.0;
        double hi = std::numeric_limits<double>::infinity();
        double p = detail::initial_guess(l_, r_, du, g_);
        for (int it = 0; it < max_iter; ++it) {
            const auto a = detail::pressure_function(p, l_, g_);
            const auto b = detail::pressure_function(p, r_, g_);
            const double f = (a.f + b.f) + du;
            // At the round-off floor of f no step can improve p (this matters near vacuum, where f
            // is steep in p and relative changes of 1e-14 may be below what f resolves).
            if (std::abs(f) <= 8.0 * eps * (std::abs(a.f) + std::abs(b.f) + std::abs(du))) return p;
            if (f < 0.0) lo = p; else hi = p;
            double next = p - f / (a.df + b.df);
            // Converged (a zero step at the root must not be mistaken for leaving the bracket).
            if (std::abs(next - p) <= tol * 0.5 * (next + p)) return next;
            if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * p;
            p = next;
        }
        return p;
    }

    detail::GasRatios g_;
    detail::Side l_;  // left state
    detail::Side r_;  // right state, mirrored (u -> -u)
    bool vacuum_ = false;
    double p_ = 0.0;
    double u_ = 0.0;
    double rho_l_ = 0.0;
    double rho_r_ = 0.0;
};

}  // namespace rsph::riemann
