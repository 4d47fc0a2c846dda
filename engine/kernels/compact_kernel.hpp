#pragma once
// A compactly supported polynomial kernel W(r, h) = norm / h^D f(q), q = r/h, from its shape:
// the members of the SphKernel contract (kernels/kernel.hpp) written once for the cubic spline
// and the Wendland kernels, which differ only in `Shape`:
//   Shape::name, default_h_factor, support_factor, norm (for dimension D)
//   Shape::at(q) -> {f(q), g(q)}: f and its slope term, both exactly +0 for q >= support_factor;
//   Shape::grad_r_power: 1 where g = -f'(q)/q is a polynomial (Wendland), 0 where g = -f'(q)
//   (the cubic spline, whose outer piece's f'/q would need a division).
// Every hot form is branch-free: the prefactor is masked to 0 at and beyond the support (a
// select), so entries there are exactly +0 and loops over pairs vectorise; the array forms run
// the same scalar helpers, so they are bitwise the scalar forms.
#include <cstddef>
#include <string_view>

#include "core/vector_clones.hpp"
#include "kernels/kernel.hpp"

namespace rsph {

struct KernelShapeValue {
    double f;  // f(q)
    double g;  // -f'(q) / q^grad_r_power >= 0
};

template <class Shape, int D>
struct CompactKernel {
    static_assert(D >= 1 && D <= 3);
    static constexpr int dimension = D;
    static constexpr double support_factor = Shape::support_factor;
    static constexpr double default_h_factor = Shape::default_h_factor;
    static constexpr std::string_view name = Shape::name;
    static constexpr double norm = Shape::norm;

    static double support(double h) { return support_factor * h; }
    static double hpow(double h) { return kernel_hpow<D>(h); }
    static double w0(double h) { return norm / hpow(h); }

    // The shape f(q) (f(0) = 1), exactly +0 beyond the support.
    static double f(double q) { return Shape::at(q).f; }

    static double w(double r, double h) { return value(r / h, w0(h)); }

    // w over an array of distances, bitwise w(r[k], h) each.
    [[RSPH_VECTOR_CLONES]] static void w(const double* r, std::size_t n, double h, double* w_out) {
        const double w0h = w0(h);
        for (std::size_t k = 0; k < n; ++k) w_out[k] = value(r[k] / h, w0h);
    }

    // dW/dr = -(w0 / h^(1 + grad_r_power)) r^grad_r_power g(q): no division, finite at r = 0
    static double dw_dr(double r, double h) { return grad(r, r / h, grad_factor(h)); }

    // dw_dr with the per-particle factors precomputed: inv_h = 1/h, factor = grad_factor(h).
    static double grad_factor(double h) {
        if constexpr (Shape::grad_r_power == 1) return -norm / (hpow(h) * h * h);
        else return -norm / (hpow(h) * h);
    }
    static double dw_dr(double r, double inv_h, double factor) { return grad(r, r * inv_h, factor); }

    // d w / d h at fixed r: -(w0 / h) (D f + q f'(q))
    static double dw_dh(double r, double h) {
        double w, dwdh;
        w_and_dw_dh(r, h, w, dwdh);
        return dwdh;
    }

    // w and d w / d h together; w_out is bitwise w(r, h), dwdh_out bitwise dw_dh(r, h).
    static void w_and_dw_dh(double r, double h, double& w_out, double& dwdh_out) {
        both(r / h, 1.0 / h, w0(h), w_out, dwdh_out);
    }

    // The same with the per-h factors precomputed (inv_h = 1/h, w0 = w0(h)): no division.
    static void w_and_dw_dh(double r, double inv_h, double w0h, double& w_out, double& dwdh_out) {
        both(r * inv_h, inv_h, w0h, w_out, dwdh_out);
    }

    // The same over arrays, bitwise the five-argument form entry by entry.
    [[RSPH_VECTOR_CLONES]] static void w_and_dw_dh(const double* r, std::size_t n, double inv_h, double w0h,
                                                   double* w_out, double* dwdh_out) {
        for (std::size_t k = 0; k < n; ++k) both(r[k] * inv_h, inv_h, w0h, w_out[k], dwdh_out[k]);
    }

private:
    static double value(double q, double w0h) { return (q < support_factor ? w0h : 0.0) * Shape::at(q).f; }
    static double grad(double r, double q, double factor) {
        const double g = Shape::at(q).g;
        if constexpr (Shape::grad_r_power == 1) return (q < support_factor ? factor : 0.0) * r * g;
        else return (q < support_factor ? factor : 0.0) * g;
    }
    static void both(double q, double inv_h, double w0h, double& w_out, double& dwdh_out) {
        const KernelShapeValue s = Shape::at(q);
        const double m = q < support_factor ? w0h : 0.0;
        w_out = m * s.f;
        if constexpr (Shape::grad_r_power == 1) dwdh_out = m * inv_h * (q * q * s.g - D * s.f);
        else dwdh_out = m * inv_h * (q * s.g - D * s.f);
    }
};

}  // namespace rsph
