#pragma once
// Every kernel the engine carries and the one place where the `kernel` key's value becomes a type.
// Adding a kernel: its header (the SphKernel contract, kernels/kernel.hpp), one entry in the
// list and the switch below, and its tests (tests/unit/test_kernels.cpp); the step's stages are
// compiled for every entry of RSPH_FOR_EACH_KERNEL (graph/step_instance.cpp.in).
#include <array>
#include <optional>
#include <string_view>

#include "kernels/cubic_spline.hpp"
#include "kernels/gaussian.hpp"
#include "kernels/wendland_c2.hpp"
#include "kernels/wendland_c4.hpp"

// X(type template) for every kernel, in the order of KernelKind.
#define RSPH_FOR_EACH_KERNEL(X) X(GaussianKernel) X(CubicSplineKernel) X(WendlandC2Kernel) X(WendlandC4Kernel)

namespace rsph {

enum class KernelKind { gaussian, cubic_spline, wendland_c2, wendland_c4 };

// f.template operator()<Kernel>() with the Kernel of `kind` in D dimensions.
template <int D, class F>
decltype(auto) with_kernel(KernelKind kind, F&& f) {
    switch (kind) {
        case KernelKind::cubic_spline: return f.template operator()<CubicSplineKernel<D>>();
        case KernelKind::wendland_c2: return f.template operator()<WendlandC2Kernel<D>>();
        case KernelKind::wendland_c4: return f.template operator()<WendlandC4Kernel<D>>();
        case KernelKind::gaussian: break;
    }
    return f.template operator()<GaussianKernel<D>>();
}

inline constexpr std::array<KernelKind, 4> all_kernels = {KernelKind::gaussian, KernelKind::cubic_spline,
                                                          KernelKind::wendland_c2, KernelKind::wendland_c4};

inline std::string_view kernel_name(KernelKind kind) {
    return with_kernel<1>(kind, []<class K>() { return K::name; });
}

inline std::optional<KernelKind> parse_kernel_kind(std::string_view s) {
    for (const KernelKind k : all_kernels)
        if (kernel_name(k) == s) return k;
    return std::nullopt;
}

// The kernel's own h_factor (the same in every dimension) and its support in units of h.
inline double default_h_factor(KernelKind kind) {
    return with_kernel<1>(kind, []<class K>() { return K::default_h_factor; });
}
inline double support_factor(KernelKind kind) {
    return with_kernel<1>(kind, []<class K>() { return K::support_factor; });
}

}  // namespace rsph
