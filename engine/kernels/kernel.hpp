#pragma once
// What a smoothing kernel provides to the stages. A kernel is a stateless type of one dimension D;
// its value is W(r, h) = w0(h) f(r / h) with compact support support_factor * h, and the stages
// call only the members listed in the concept below, so any type that satisfies it can be chosen
// by the `kernel` key (kernels/kernel_table.hpp).
//
//   w(r, h), dw_dr(r, h), dw_dh(r, h)       eqs. (19)-(20) and d W / d h at fixed r
//   w0(h)                                   the prefactor W(0, h) / f(0) (norm / h^D)
//   grad_factor(h), dw_dr(r, inv_h, factor) dW/dr with the per-particle factor precomputed: linear
//                                           in `factor` (so a pair can fold 1/rho^2 into it) and
//                                           with no division
//   w(r[], n, h, out), w_and_dw_dh(r[], n, inv_h, w0, w[], dwdh[])
//                                           array forms, bitwise the scalar ones, in loops that
//                                           vectorise (no branch: entries past the support masked)
//   default_h_factor                        h = h_factor (m / rho)^(1/D) when the case sets none
//   name                                    the `kernel` key's value
#include <concepts>
#include <cstddef>
#include <string_view>

namespace rsph {

template <class K>
concept SphKernel = requires(double r, double h, const double* rs, std::size_t n, double* out, double* out2) {
    { K::dimension } -> std::convertible_to<int>;
    { K::support_factor } -> std::convertible_to<double>;
    { K::default_h_factor } -> std::convertible_to<double>;
    { K::name } -> std::convertible_to<std::string_view>;
    { K::support(h) } -> std::same_as<double>;
    { K::w(r, h) } -> std::same_as<double>;
    { K::dw_dr(r, h) } -> std::same_as<double>;
    { K::dw_dh(r, h) } -> std::same_as<double>;
    { K::w0(h) } -> std::same_as<double>;
    { K::grad_factor(h) } -> std::same_as<double>;
    { K::dw_dr(r, r, h) } -> std::same_as<double>;
    K::w(rs, n, h, out);
    K::w_and_dw_dh(rs, n, r, h, out, out2);
};

// h^D, the volume factor of every normalisation.
template <int D>
constexpr double kernel_hpow(double h) {
    if constexpr (D == 1) return h;
    else if constexpr (D == 2) return h * h;
    else return h * h * h;
}

}  // namespace rsph
