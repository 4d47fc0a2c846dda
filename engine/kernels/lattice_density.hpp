#pragma once
// The density sum of a kernel over a uniform lattice differs from m / dx^d by a relative bias
// that depends only on h / dx: the kernel's sum over the lattice points is not its integral
// (aliasing, plus the cut at the support). For the truncated Gaussian in 1D it is 6.9e-4 at
// h_factor 0.9 and 3.3e-5 at 1.1. A lattice at spacing (m/rho)^(1/d) therefore starts at
// rho (1 + bias), and with the internal energy of the target state at p (1 + bias): the run then
// solves the problem with rho and p scaled by 1 + bias, an error that does not shrink with the
// resolution (it is the floor of the undisturbed states in the convergence study).
//
// lattice_density_ratio() is 1 + bias for a cubic lattice of unit spacing, with h from the same
// relation as the density stage, h = h_factor (m / rho)^(1/d). A lattice whose spacing is
// stretched by ratio^(1/d) sums to the target density.
#include <cmath>

namespace rsph {

struct LatticeDensity {
    double ratio;      // density sum * dx^d / m
    double h_over_dx;  // the consistent h, in lattice spacings
};

template <class Kernel>
LatticeDensity lattice_density_ratio(double h_factor) {
    constexpr int D = Kernel::dimension;
    auto sum = [](double h) {
        const int n = static_cast<int>(std::ceil(Kernel::support(h)));
        double s = 0.0;
        // all lattice points k in [-n, n]^D; those beyond the support add exactly 0
        for (int i = -n; i <= n; ++i) {
            if constexpr (D == 1) {
                s += Kernel::w(std::abs(static_cast<double>(i)), h);
            } else {
                for (int j = -n; j <= n; ++j) {
                    if constexpr (D == 2) {
                        s += Kernel::w(std::sqrt(double(i) * i + double(j) * j), h);
                    } else {
                        for (int k = -n; k <= n; ++k)
                            s += Kernel::w(std::sqrt(double(i) * i + double(j) * j + double(k) * k), h);
                    }
                }
            }
        }
        return s;
    };
    // h - h_factor ratio(h)^(-1/d) rises with h, and jumps up where a lattice point enters the
    // support; bisection finds its root or, where it jumps over zero, keeps the lower end with
    // that point left out, as the density stage does (stages/density.hpp).
    double lo = 0.5 * h_factor, hi = 2.0 * h_factor;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (mid - h_factor * std::pow(sum(mid), -1.0 / D) < 0.0 ? lo : hi) = mid;
    }
    const double h = lo, ratio = sum(h);
    return {ratio, h};
}

}  // namespace rsph
