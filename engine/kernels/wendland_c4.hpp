#pragma once
// Wendland C4 kernel (Wendland 1995), in the form of Dehnen & Aly 2012, MNRAS 425, 1068, table 1.
// With the support radius H = 2h and s = r/H in [0, 1]:
//   1D:     f = (1 - s)^5 (1 + 5 s + 8 s^2),       W = 3/2 / H f
//   2D, 3D: f = (1 - s)^6 (1 + 6 s + 35/3 s^2),    W = 9/pi / H^2 f (2D),  495/(32 pi) / H^3 f (3D)
// so W(r, h) = norm / h^D f with norm = (the table's constant) / 2^D, f(0) = 1, and unit integral.
// Its Fourier transform is non-negative: no pairing instability at large neighbour numbers.
//
// Lattice neighbours (points of a cubic lattice of spacing dx with r < 2h, the particle itself
// included) at the default h = 1.3 dx: 5 in 1D, 21 in 2D, 81 in 3D (the volume estimates
// 2 (2.6), pi (2.6)^2, 4 pi/3 (2.6)^3 are 5.2, 21.2, 73.6).
//
// The contract it fulfils is kernels/kernel.hpp's SphKernel, through kernels/compact_kernel.hpp.
#include <numbers>
#include <string_view>

#include "kernels/compact_kernel.hpp"

namespace rsph {

template <int D>
struct WendlandC4Shape {
    static constexpr std::string_view name = "wendland_c4";
    static constexpr double default_h_factor = 1.3;
    static constexpr double support_factor = 2.0;  // |x - x'| < H = 2h
    static constexpr int grad_r_power = 1;
    // Dehnen & Aly's constant for H, divided by 2^D (exact) for h
    static constexpr double norm =
        (D == 1 ? 3.0 / 2.0 : D == 2 ? 9.0 / std::numbers::pi : 495.0 / (32.0 * std::numbers::pi)) / double(1 << D);
    static KernelShapeValue at(double q) {
        const double s = 0.5 * q;  // r / H
        const double u = 1.0 - s;
        const double t = u > 0.0 ? u : 0.0;  // clamped: every value is +0 beyond the support
        const double t2 = t * t;
        const double t4 = t2 * t2;
        if constexpr (D == 1) {
            // f = t^5 (1 + 5s + 8s^2), f'(q) = -7/2 q t^4 (1 + 4s)
            return {t4 * t * (1.0 + s * (5.0 + 8.0 * s)), 3.5 * t4 * (1.0 + 4.0 * s)};
        } else {
            // f = t^6 (1 + 6s + 35/3 s^2), f'(q) = -14/3 q t^5 (1 + 5s)
            return {t4 * t2 * (1.0 + s * (6.0 + (35.0 / 3.0) * s)), (14.0 / 3.0) * (t4 * t) * (1.0 + 5.0 * s)};
        }
    }
};

template <int D>
using WendlandC4Kernel = CompactKernel<WendlandC4Shape<D>, D>;

}  // namespace rsph
