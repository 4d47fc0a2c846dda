#pragma once
// Wendland C2 kernel (Wendland 1995), in the form of Dehnen & Aly 2012, MNRAS 425, 1068, table 1.
// With the support radius H = 2h and s = r/H in [0, 1]:
//   1D:     f = (1 - s)^3 (1 + 3 s),  W = 5/4 / H f
//   2D, 3D: f = (1 - s)^4 (1 + 4 s),  W = 7/pi / H^2 f (2D),  21/(2 pi) / H^3 f (3D)
// so W(r, h) = norm / h^D f with norm = (the table's constant) / 2^D, f(0) = 1, and unit integral.
// Its Fourier transform is non-negative: no pairing instability at large neighbour numbers.
//
// Lattice neighbours (points of a cubic lattice of spacing dx with r < 2h, the particle itself
// included) at the default h = 1.1 dx: 5 in 1D, 13 in 2D, 33 in 3D (the volume estimates
// 2 (2.2), pi (2.2)^2, 4 pi/3 (2.2)^3 are 4.4, 15.2, 44.6: about half the Gaussian's 82 at 0.9).
// The 1D tubes are less accurate there (Test 1 with RSPH: L1(rho) 0.0089, 0.0057 at 1.2, the
// Gaussian's 0.0039), but at 1.2 to 1.4 RSPH drives e < 0 in Test 5's near vacuum.
//
// The contract it fulfils is kernels/kernel.hpp's SphKernel, through kernels/compact_kernel.hpp.
#include <numbers>
#include <string_view>

#include "kernels/compact_kernel.hpp"

namespace rsph {

template <int D>
struct WendlandC2Shape {
    static constexpr std::string_view name = "wendland_c2";
    static constexpr double default_h_factor = 1.1;
    static constexpr double support_factor = 2.0;  // |x - x'| < H = 2h
    static constexpr int grad_r_power = 1;
    // Dehnen & Aly's constant for H, divided by 2^D (exact) for h
    static constexpr double norm =
        (D == 1 ? 5.0 / 4.0 : D == 2 ? 7.0 / std::numbers::pi : 21.0 / (2.0 * std::numbers::pi)) / double(1 << D);
    static KernelShapeValue at(double q) {
        const double s = 0.5 * q;  // r / H
        const double u = 1.0 - s;
        const double t = u > 0.0 ? u : 0.0;  // clamped: every value is +0 beyond the support
        const double t2 = t * t;
        if constexpr (D == 1) {
            // f = t^3 (1 + 3s), f'(q) = -3 q t^2
            return {t2 * t * (1.0 + 3.0 * s), 3.0 * t2};
        } else {
            // f = t^4 (1 + 4s), f'(q) = -5 q t^3
            return {t2 * t2 * (1.0 + 4.0 * s), 5.0 * (t2 * t)};
        }
    }
};

template <int D>
using WendlandC2Kernel = CompactKernel<WendlandC2Shape<D>, D>;

}  // namespace rsph
