#pragma once
// The density sum of a kernel over a uniform lattice differs from m / dx^d by a relative bias
// that depends only on h / dx: the kernel's sum over the lattice points is not its integral
// (aliasing, plus the cut at the support). For the truncated Gaussian in 1D it is 6.9e-4 at
// h_factor 0.9 and 3.3e-5 at 1.1. A lattice at spacing (m/rho)^(1/d) therefore starts at
// rho (1 + bias), and with the internal energy of the target state at p (1 + bias): the run then
// solves the problem with rho and p scaled by 1 + bias, an error that does not shrink with the
// resolution (it is the floor of the undisturbed states in the convergence study).
//
// The kernel gradient has the same kind of lattice error, larger: the SPH gradient of a linear
// field f = g x on a uniform lattice, sum_b (m_b / rho_b) (f_b - f_a) dW/dx, is g times
// `gradient` != 1 (0.98872 at h_factor 0.9 in 1D: by Poisson summation the aliasing term of
// x W'(x) carries a factor 1 - 2 pi^2 (h/dx)^2 more than that of W). The pair forces' pressure
// gradients and the energy equation's divergence share it, so at a fixed h/dx the scheme
// accelerates gas 1.1 % too little and the compression work does not match the summation
// density's change: errors that do not shrink with the resolution. `kernel_gradient: calibrated`
// divides every kernel gradient by it (schemes/scheme_config.hpp), a constant factor for the
// whole run, so momentum and energy stay conserved to round-off.
//
// lattice_ratios() gives both for a cubic lattice of unit spacing, with h from the same
// relation as the density stage, h = h_factor (m / rho)^(1/d). A lattice whose spacing is
// stretched by ratio^(1/d) sums to the target density (the shock tube's `match_density`; the free
// jet keeps its lattice and sets e from the summed density instead, cases/free_jet_run.cpp).
#include <cmath>

namespace rsph {

struct LatticeRatios {
    double ratio;      // density sum * dx^d / m
    double h_over_dx;  // the consistent h, in lattice spacings
    double gradient;   // SPH gradient of a linear field / its slope (rho from the sum)
};

template <class Kernel>
LatticeRatios lattice_ratios(double h_factor) {
    constexpr int D = Kernel::dimension;
    // f(x_k, r_k) summed over the lattice points k in [-n, n]^D, x_k the first coordinate, r_k = |k|
    auto lattice_sum = [](double h, auto&& f) {
        const int n = static_cast<int>(std::ceil(Kernel::support(h)));
        double s = 0.0;
        for (int i = -n; i <= n; ++i) {
            if constexpr (D == 1) {
                s += f(double(i), std::abs(double(i)));
            } else {
                for (int j = -n; j <= n; ++j) {
                    if constexpr (D == 2) {
                        s += f(double(i), std::sqrt(double(i) * i + double(j) * j));
                    } else {
                        for (int k = -n; k <= n; ++k)
                            s += f(double(i), std::sqrt(double(i) * i + double(j) * j + double(k) * k));
                    }
                }
            }
        }
        return s;
    };
    // points beyond the support add exactly 0
    auto sum = [&](double h) { return lattice_sum(h, [h](double, double r) { return Kernel::w(r, h); }); };
    // h - h_factor ratio(h)^(-1/d) rises with h, and jumps up where a lattice point enters the
    // support; bisection finds its root or, where it jumps over zero, keeps the lower end with
    // that point left out, as the density stage does (stages/density.hpp).
    double lo = 0.5 * h_factor, hi = 2.0 * h_factor;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (mid - h_factor * std::pow(sum(mid), -1.0 / D) < 0.0 ? lo : hi) = mid;
    }
    const double h = lo, ratio = sum(h);
    // sum_b (m/rho) x_b (-dW/dx)(x_b) with m = 1, rho = ratio: -dW/dx = -dw_dr(r) x / r
    const double slope = lattice_sum(h, [h](double x, double r) { return r > 0.0 ? -Kernel::dw_dr(r, h) * x * x / r : 0.0; });
    return {ratio, h, slope / ratio};
}

}  // namespace rsph
