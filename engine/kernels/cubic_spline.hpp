#pragma once
// Monaghan's M4 cubic spline (Monaghan & Lattanzio 1985, A&A 149, 135), support 2h. With q = r/h,
//   f(q) = 1 - 3/2 q^2 + 3/4 q^3   (0 <= q < 1)
//          1/4 (2 - q)^3           (1 <= q < 2)
//          0                       (q >= 2)
// and W(r, h) = norm / h^D f(q), norm = 2/3 (1D), 10/(7 pi) (2D), 1/pi (3D): unit integral.
//
// Lattice neighbours (points of a cubic lattice of spacing dx with r < 2h, the particle itself
// included) at the default h = 1.2 dx: 5 in 1D, 21 in 2D, 57 in 3D (the volume estimates
// 2 (2.4), pi (2.4)^2, 4 pi/3 (2.4)^3 are 4.8, 18.1, 57.9).
//
// The contract it fulfils is kernels/kernel.hpp's SphKernel, through kernels/compact_kernel.hpp.
#include <numbers>
#include <string_view>

#include "kernels/compact_kernel.hpp"

namespace rsph {

template <int D>
struct CubicSplineShape {
    static constexpr std::string_view name = "cubic_spline";
    static constexpr double default_h_factor = 1.2;
    static constexpr double support_factor = 2.0;  // |x - x'| < 2h
    static constexpr int grad_r_power = 0;  // g = -f'(q): f'/q of the outer piece would divide
    // integral of f over the ball |q| <= 2 is 1 / norm
    static constexpr double norm = D == 1 ? 2.0 / 3.0 : D == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;
    static KernelShapeValue at(double q) {
        const double u = 2.0 - q;
        const double a = u > 0.0 ? u : 0.0;  // clamped: the outer piece is +0 beyond the support
        const double inner_f = 1.0 + q * q * (0.75 * q - 1.5);
        const double inner_s = q * (3.0 - 2.25 * q);
        const double outer_f = 0.25 * (a * a * a);
        const double outer_s = 0.75 * (a * a);
        const bool in = q < 1.0;
        return {in ? inner_f : outer_f, in ? inner_s : outer_s};
    }
};

template <int D>
using CubicSplineKernel = CompactKernel<CubicSplineShape<D>, D>;

}  // namespace rsph
