#pragma once
// Truncated Gaussian kernel, eqs. (19)-(20), support 3h. The normalisation is that of the
// truncated kernel in d dimensions, so that its integral over the support is exactly 1
// (eq. 19's 1/(h sqrt(pi))^d is the untruncated one; they differ by ~2e-5 in 1D).
//
// exp(-q^2) is kernel_exp (kernels/kernel_exp.hpp): within 2 ulp of std::exp, and vectorisable.
//
// The contract it fulfils is kernels/kernel.hpp's SphKernel.
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string_view>

#include "core/vector_clones.hpp"
#include "kernels/kernel.hpp"
#include "kernels/kernel_exp.hpp"

namespace rsph {

template <int D>
struct GaussianKernel {
    static constexpr int dimension = D;
    static constexpr double support_factor = 3.0;  // |x - x'| <= 3h
    // The paper's 0.9: 2 x 2.7 neighbours in 1D, 23 in 2D, 82 in 3D on a lattice.
    static constexpr double default_h_factor = 0.9;
    static constexpr std::string_view name = "gaussian";

    static double support(double h) { return support_factor * h; }

    // 1 / integral of exp(-q^2) over the ball |q| <= 3 in D dimensions. A static member, set
    // before main, rather than a function-local static: reading it needs no initialisation guard,
    // a branch that would keep the loops over pairs from vectorising. (So no other static
    // initialiser may evaluate the kernel: their order across translation units is unspecified.)
    static double norm() { return norm_value; }

    static double hpow(double h) { return kernel_hpow<D>(h); }
    static double w0(double h) { return norm() / hpow(h); }

    // eq. (19)
    static double w(double r, double h) {
        const double q = r / h;
        if (q > support_factor) return 0.0;
        return norm() / hpow(h) * kernel_exp(-q * q);
    }

    // w over an array of distances, bitwise w(r[k], h) each, in a loop the compiler vectorises.
    [[RSPH_VECTOR_CLONES]] static void w(const double* r, std::size_t n, double h, double* w_out) {
        const double w0 = norm() / hpow(h);
        for (std::size_t k = 0; k < n; ++k) {
            const double q = r[k] / h;
            // no branch: every entry is evaluated and those beyond the support masked to 0
            w_out[k] = (q > support_factor ? 0.0 : w0) * kernel_exp(-q * q);
        }
    }

    // eq. (20): grad w = dw_dr * (x - x') / r
    // Both forms select instead of branching (the same value), so loops over pairs vectorise.
    static double dw_dr(double r, double h) {
        const double q = r / h;
        return (q > support_factor ? 0.0 : -2.0 * q / h * norm() / hpow(h)) * kernel_exp(-q * q);
    }

    // dw_dr with the per-particle factors precomputed: inv_h = 1/h, factor = grad_factor(h).
    // The same function to round-off, with no division; for loops where h is fixed per particle.
    static double grad_factor(double h) { return -2.0 * norm() / (hpow(h) * h * h); }
    static double dw_dr(double r, double inv_h, double factor) {
        const double q = r * inv_h;
        return (q > support_factor ? 0.0 : factor * r) * kernel_exp(-q * q);
    }

    // w and d w / d h at fixed r together (one exp), for the Newton iteration on h.
    static void w_and_dw_dh(double r, double h, double& w_out, double& dwdh_out) {
        const double q = r / h;
        if (q > support_factor) {
            w_out = dwdh_out = 0.0;
            return;
        }
        w_out = norm() / hpow(h) * kernel_exp(-q * q);
        dwdh_out = w_out * (2.0 * q * q - D) / h;
    }

    // The same with the per-h factors precomputed (inv_h = 1/h, w0 = norm()/h^D): no division.
    static void w_and_dw_dh(double r, double inv_h, double w0, double& w_out, double& dwdh_out) {
        const double q = r * inv_h;
        if (q > support_factor) {
            w_out = dwdh_out = 0.0;
            return;
        }
        w_out = w0 * kernel_exp(-q * q);
        dwdh_out = w_out * (2.0 * q * q - D) * inv_h;
    }

    // The same over arrays, in a loop the compiler vectorises (the sums over them stay with the
    // caller, in its order).
    [[RSPH_VECTOR_CLONES]] static void w_and_dw_dh(const double* r, std::size_t n, double inv_h, double w0, double* w_out,
                                                   double* dwdh_out) {
        for (std::size_t k = 0; k < n; ++k) {
            const double q = r[k] * inv_h;
            // No branch: every entry is evaluated (kernel_exp stays finite far beyond the support)
            // and those beyond it are masked to 0.
            const double w = (q > support_factor ? 0.0 : w0) * kernel_exp(-q * q);
            w_out[k] = w;
            dwdh_out[k] = w * (2.0 * q * q - D) * inv_h;
        }
    }

    // d w / d h at fixed r, for the Newton iteration on h.
    static double dw_dh(double r, double h) {
        const double q = r / h;
        if (q > support_factor) return 0.0;
        return norm() / hpow(h) * kernel_exp(-q * q) * (2.0 * q * q - D) / h;
    }

private:
    static double compute_norm() {
        constexpr double pi = std::numbers::pi;
        constexpr double R = support_factor;
        const double tail = std::exp(-R * R);
        if constexpr (D == 1) return 1.0 / (std::sqrt(pi) * std::erf(R));
        else if constexpr (D == 2) return 1.0 / (pi * (1.0 - tail));
        else return 1.0 / (std::pow(pi, 1.5) * std::erf(R) - 2.0 * pi * R * tail);
    }
    static inline const double norm_value = compute_norm();
};

}  // namespace rsph
