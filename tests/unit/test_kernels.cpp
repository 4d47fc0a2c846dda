// The four smoothing kernels (kernels/gaussian.hpp, cubic_spline.hpp, wendland_c2.hpp,
// wendland_c4.hpp) in 1, 2 and 3 dimensions against the SphKernel contract (kernels/kernel.hpp):
// unit integral, compact support, derivatives that match finite differences, the precomputed and
// array forms against the scalar ones, the central values, and the lattice density and gradient
// ratios at each kernel's default h_factor (kernels/lattice_ratios.hpp), which the SPH gradient
// of a linear field on a lattice reproduces.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <vector>

#include "kernels/cubic_spline.hpp"
#include "kernels/gaussian.hpp"
#include "kernels/kernel.hpp"
#include "kernels/lattice_ratios.hpp"
#include "kernels/wendland_c2.hpp"
#include "kernels/wendland_c4.hpp"

using namespace rsph;

#define RSPH_ALL_KERNELS                                                                                           \
    GaussianKernel<1>, GaussianKernel<2>, GaussianKernel<3>, CubicSplineKernel<1>, CubicSplineKernel<2>,           \
        CubicSplineKernel<3>, WendlandC2Kernel<1>, WendlandC2Kernel<2>, WendlandC2Kernel<3>, WendlandC4Kernel<1>, \
        WendlandC4Kernel<2>, WendlandC4Kernel<3>
// the kernels whose value tapers to 0 at the support (the Gaussian is truncated there instead)
#define RSPH_COMPACT_KERNELS                                                                                   \
    CubicSplineKernel<1>, CubicSplineKernel<2>, CubicSplineKernel<3>, WendlandC2Kernel<1>, WendlandC2Kernel<2>, \
        WendlandC2Kernel<3>, WendlandC4Kernel<1>, WendlandC4Kernel<2>, WendlandC4Kernel<3>

static_assert(SphKernel<GaussianKernel<1>> && SphKernel<GaussianKernel<2>> && SphKernel<GaussianKernel<3>>);
static_assert(SphKernel<CubicSplineKernel<1>> && SphKernel<CubicSplineKernel<2>> && SphKernel<CubicSplineKernel<3>>);
static_assert(SphKernel<WendlandC2Kernel<1>> && SphKernel<WendlandC2Kernel<2>> && SphKernel<WendlandC2Kernel<3>>);
static_assert(SphKernel<WendlandC4Kernel<1>> && SphKernel<WendlandC4Kernel<2>> && SphKernel<WendlandC4Kernel<3>>);

namespace {

constexpr double pi = std::numbers::pi;

template <class K>
constexpr bool is_gaussian = K::name == std::string_view("gaussian");

// f(0) in W = w0(h) f(r/h): exp(0) = 1 for the Gaussian, K::f(0) for the others.
template <class K>
double shape_at_0() {
    if constexpr (requires { K::f(0.0); }) return K::f(0.0);
    else return 1.0;
}

// q = r/h at which a kernel's forms give exactly 0: at and beyond the support for the tapers, beyond
// it for the truncated Gaussian
template <class K>
bool past(double q) {
    return is_gaussian<K> ? q > K::support_factor : q >= K::support_factor;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Surface of the unit sphere in D dimensions: 2, 2 pi, 4 pi.
template <int D>
double sphere_surface() {
    if constexpr (D == 1) return 2.0;
    else if constexpr (D == 2) return 2.0 * pi;
    else return 4.0 * pi;
}

// integral of w over the support in D dimensions, by composite Simpson in r with the surface
// factor; the last node takes the value from just inside (the Gaussian jumps to 0 there).
template <class K>
double integral(double h, int intervals) {
    constexpr int D = K::dimension;
    const double R = K::support(h);
    const double step = R / intervals;
    double sum = 0.0;
    for (int k = 0; k <= intervals; ++k) {
        const double r = k == intervals ? std::nextafter(R, 0.0) : k * step;
        const double f = K::w(r, h) * sphere_surface<D>() * std::pow(r, D - 1);
        const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        sum += weight * f;
    }
    return sum * step / 3.0;
}

// Distances for the array forms: 0, a sweep past the support, the support itself and its
// neighbours in double, and far beyond (1e6 h). 97 entries: not a multiple of any vector width.
template <class K>
std::vector<double> array_distances(double h) {
    const double R = K::support(h);
    std::vector<double> r = {0.0, std::nextafter(R, 0.0), R, std::nextafter(R, 2.0 * R), 1.5 * R, 1e6 * h, 1e3};
    for (int k = 1; r.size() < 97; ++k) r.push_back(1.3 * R * k / 90.0);
    return r;
}

}  // namespace

TEST_CASE("kernels: names, supports and default h_factors") {
    CHECK(GaussianKernel<3>::name == "gaussian");
    CHECK(CubicSplineKernel<3>::name == "cubic_spline");
    CHECK(WendlandC2Kernel<3>::name == "wendland_c2");
    CHECK(WendlandC4Kernel<3>::name == "wendland_c4");
    CHECK(CubicSplineKernel<1>::default_h_factor == 1.2);
    CHECK(WendlandC2Kernel<2>::default_h_factor == 1.1);
    CHECK(WendlandC4Kernel<3>::default_h_factor == 1.3);
    CHECK(CubicSplineKernel<2>::support_factor == 2.0);
    CHECK(WendlandC2Kernel<3>::support_factor == 2.0);
    CHECK(WendlandC4Kernel<1>::support_factor == 2.0);
}

TEST_CASE_TEMPLATE("kernels: unit integral over the support", K, RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    for (double h : {1.0, 0.37, 2.5}) {
        CAPTURE(h);
        CHECK(std::abs(integral<K>(h, 20000) - 1.0) < 1e-8);
    }
}

TEST_CASE_TEMPLATE("kernels: compact support, exactly +0 beyond it", K, RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    const double sf = K::support_factor;
    for (double h : {0.01, 0.3, 1.0, 7.0}) {
        CAPTURE(h);
        CHECK(K::support(h) == sf * h);
        const double inv_h = 1.0 / h, factor = K::grad_factor(h);
        for (double q : {sf * (1.0 + 1e-12), sf + 0.001, 1.5 * sf, 10.0, 1e6}) {
            CAPTURE(q);
            const double r = q * h;
            for (const double v : {K::w(r, h), K::dw_dr(r, h), K::dw_dh(r, h), K::dw_dr(r, inv_h, factor)}) {
                CHECK(v == 0.0);
                CHECK_FALSE(std::signbit(v));
            }
        }
        // just inside the support the kernel is still positive and falling
        const double inside = std::nextafter(K::support(h), 0.0);
        CHECK(K::w(inside, h) > 0.0);
        CHECK(K::dw_dr(0.999 * K::support(h), h) < 0.0);
        if constexpr (!is_gaussian<K>) {
            // a taper, not a truncation: 0 at the support itself too
            CHECK(K::w(K::support(h), h) == 0.0);
            CHECK(K::dw_dr(K::support(h), h) == 0.0);
            CHECK(K::dw_dh(K::support(h), h) == 0.0);
            // (not the precomputed form: 2h * inv_h may round to just below 2, a value ~1e-48 w0/h)
        }
    }
}

// Central differences, step 1e-5 of the scale: truncation error ~1e-10, rounding ~1e-11.
TEST_CASE_TEMPLATE("kernels: dw_dr and dw_dh match finite differences", K, RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    std::vector<double> fractions = {0.0, 0.05, 0.15, 0.25, 1.0 / 3.0, 0.5, 0.6, 0.75, 0.9, 0.95};
    if constexpr (!is_gaussian<K>) {
        fractions.push_back(0.999);  // across the support: the tapers are smooth there
        fractions.push_back(1.0);
    }
    for (double h : {0.05, 1.0, 3.7}) {
        for (double frac : fractions) {
            const double r = frac * K::support(h);
            CAPTURE(h);
            CAPTURE(r / h);
            const double scale = K::w0(h) / h;  // size of the derivatives
            const double dr = 1e-5 * h;
            if (r >= dr) {
                const double fd = (K::w(r + dr, h) - K::w(r - dr, h)) / (2.0 * dr);
                CHECK(std::abs(K::dw_dr(r, h) - fd) < 1e-8 * scale);
            } else {
                CHECK(K::dw_dr(r, h) == 0.0);  // flat at the centre
            }
            const double dh = 1e-5 * h;
            const double fdh = (K::w(r, h + dh) - K::w(r, h - dh)) / (2.0 * dh);
            CHECK(std::abs(K::dw_dh(r, h) - fdh) < 1e-8 * scale);
        }
    }
}

TEST_CASE_TEMPLATE("kernels: dw_dr and w_and_dw_dh with precomputed factors equal the plain forms", K,
                   RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    const double sf = K::support_factor;
    for (double h : {0.05, 1.0, 3.7}) {
        const double inv_h = 1.0 / h, factor = K::grad_factor(h), w0 = K::w0(h);
        for (double q : {0.0, 1e-9, 0.1, 0.5, 0.7071, 1.0, 1.3, 0.5 * sf, 0.9 * sf, 0.999 * sf, sf * (1 + 1e-12), 4.0}) {
            CAPTURE(h);
            CAPTURE(q);
            const double r = q * h;
            const double want = K::dw_dr(r, h), got = K::dw_dr(r, inv_h, factor);
            CHECK(std::isfinite(got));
            CHECK(std::abs(got - want) <= 1e-14 * w0 / h);
            double w, dwdh;
            K::w_and_dw_dh(r, inv_h, w0, w, dwdh);
            CHECK(std::abs(w - K::w(r, h)) <= 1e-14 * w0);
            CHECK(std::abs(dwdh - K::dw_dh(r, h)) <= 1e-13 * w0 / h);
            if (q > sf) CHECK((got == 0.0 && w == 0.0 && dwdh == 0.0));
        }
    }
}

// The array forms run the scalar helpers (and may run a vector clone of them: kernels compiled
// for x86-64-v3 against the scalar calls here): every entry bitwise, finite, 0 past the support.
TEST_CASE_TEMPLATE("kernels: array forms are bitwise the scalar ones", K, RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    for (double h : {0.7, 1.0, 3.3e-3}) {
        CAPTURE(h);
        const std::vector<double> r = array_distances<K>(h);
        const double inv_h = 1.0 / h, w0 = K::w0(h);
        std::vector<double> w(r.size()), wd(r.size()), d(r.size());
        K::w(r.data(), r.size(), h, w.data());
        K::w_and_dw_dh(r.data(), r.size(), inv_h, w0, wd.data(), d.data());
        for (std::size_t k = 0; k < r.size(); ++k) {
            CAPTURE(r[k]);
            CHECK(bits(w[k]) == bits(K::w(r[k], h)));
            double ws, ds;
            K::w_and_dw_dh(r[k], inv_h, w0, ws, ds);
            CHECK(bits(wd[k]) == bits(ws));
            CHECK(bits(d[k]) == bits(ds));
            CHECK(std::isfinite(w[k]));
            CHECK(std::isfinite(d[k]));
            // +0 wherever the q the form computes is at or past the support (past it for the
            // truncated Gaussian): r / h for w, r * inv_h for w_and_dw_dh
            if (past<K>(r[k] / h)) CHECK(bits(w[k]) == 0);
            if (past<K>(r[k] * inv_h)) {
                CHECK(bits(wd[k]) == 0);
                CHECK(bits(d[k]) == 0);
            }
        }
    }
}

// The four-argument w_and_dw_dh(r, h, ...) of the new kernels is bitwise w(r, h) and dw_dh(r, h).
TEST_CASE_TEMPLATE("kernels: w_and_dw_dh(r, h) is bitwise w and dw_dh", K, RSPH_COMPACT_KERNELS) {
    for (double h : {0.7, 2.0}) {
        for (double r : array_distances<K>(h)) {
            CAPTURE(r);
            double w, d;
            K::w_and_dw_dh(r, h, w, d);
            CHECK(bits(w) == bits(K::w(r, h)));
            CHECK(bits(d) == bits(K::dw_dh(r, h)));
        }
    }
}

TEST_CASE_TEMPLATE("kernels: w0(h) f(0) is the central value", K, RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    CHECK(shape_at_0<K>() == 1.0);
    for (double h : {0.02, 1.0, 4.5}) {
        CAPTURE(h);
        CHECK(K::w0(h) * shape_at_0<K>() == K::w(0.0, h));
    }
}

// W(0, h) from the published constants, by hand: Monaghan & Lattanzio 1985 for the spline,
// Dehnen & Aly 2012 table 1 (constants for the support radius H = 2h) for Wendland.
TEST_CASE("kernels: central values against the published normalisations") {
    for (double h : {0.02, 1.0, 4.5}) {
        CAPTURE(h);
        const double H = 2.0 * h;
        auto near = [](double got, double want) { return std::abs(got / want - 1.0) < 1e-15; };
        CHECK(near(CubicSplineKernel<1>::w(0.0, h), 2.0 / 3.0 / h));
        CHECK(near(CubicSplineKernel<2>::w(0.0, h), 10.0 / (7.0 * pi) / (h * h)));
        CHECK(near(CubicSplineKernel<3>::w(0.0, h), 1.0 / pi / (h * h * h)));
        CHECK(near(WendlandC2Kernel<1>::w(0.0, h), 5.0 / 4.0 / H));
        CHECK(near(WendlandC2Kernel<2>::w(0.0, h), 7.0 / pi / (H * H)));
        CHECK(near(WendlandC2Kernel<3>::w(0.0, h), 21.0 / (2.0 * pi) / (H * H * H)));
        CHECK(near(WendlandC4Kernel<1>::w(0.0, h), 3.0 / 2.0 / H));
        CHECK(near(WendlandC4Kernel<2>::w(0.0, h), 9.0 / pi / (H * H)));
        CHECK(near(WendlandC4Kernel<3>::w(0.0, h), 495.0 / (32.0 * pi) / (H * H * H)));
        // the truncated Gaussian: eq. (19)'s 1/(h sqrt(pi))^D over the share of its mass within 3h
        CHECK(near(GaussianKernel<1>::w(0.0, h), 1.0 / (std::sqrt(pi) * std::erf(3.0)) / h));
        CHECK(near(GaussianKernel<2>::w(0.0, h), 1.0 / (pi * (1.0 - std::exp(-9.0))) / (h * h)));
    }
    // the shapes at a few q = r/h, by hand
    CHECK(CubicSplineKernel<3>::f(0.5) == 0.71875);  // 1 - 3/8 + 3/32
    CHECK(CubicSplineKernel<3>::f(1.0) == 0.25);
    CHECK(CubicSplineKernel<3>::f(1.5) == 0.03125);  // (1/2)^3 / 4
    CHECK(WendlandC2Kernel<1>::f(1.0) == 0.3125);    // (1/2)^3 (1 + 3/2)
    CHECK(WendlandC2Kernel<3>::f(1.0) == 0.1875);    // (1/2)^4 (1 + 2)
    CHECK(WendlandC4Kernel<1>::f(1.0) == 0.171875);  // (1/2)^5 (1 + 5/2 + 2)
    CHECK(WendlandC4Kernel<3>::f(1.0) == doctest::Approx(83.0 / 768.0).epsilon(1e-15));  // (1/2)^6 (1 + 3 + 35/12)
    CHECK(WendlandC2Kernel<2>::w(1.0, 1.0) == WendlandC2Kernel<2>::w0(1.0) * 0.1875);
}

// Lattice density and gradient ratios at each kernel's default h_factor, as measured: they
// document the bias a run starts with on an unstretched lattice and the factor that
// `kernel_gradient: calibrated` divides out. Wendland C2's gradient error at its default is the
// largest (7.9 % in 1D, 5.0 % in 2D); the others are within 3 %.
namespace {

struct Expected {
    double ratio, h_over_dx, gradient, gradient_tolerance;
};

template <class K>
Expected expected_lattice() {
    constexpr int D = K::dimension;
    constexpr std::string_view n = K::name;
    if constexpr (n == "gaussian") {
        if constexpr (D == 1) return {1.0006857731819732, 0.89938322710253649, 0.98872329461722119, 0.03};
        else if constexpr (D == 2) return {1.0013715853591081, 0.89938342078422329, 0.98801419877354191, 0.03};
        else return {1.0021968655805076, 0.89934190392325064, 0.98731184614921008, 0.03};
    } else if constexpr (n == "cubic_spline") {
        if constexpr (D == 1) return {1.0017642319400386, 1.197886650111327, 1.020437618702402, 0.03};
        else if constexpr (D == 2) return {0.99975511472168077, 1.2001469581584592, 0.99106190892227186, 0.03};
        else return {1.0008253226134567, 1.1996700524800752, 0.98089531719210676, 0.03};
    } else if constexpr (n == "wendland_c2") {
        if constexpr (D == 1) return {1.0078610818694904, 1.0914202560134578, 0.92067374604064756, 0.08};
        else if constexpr (D == 2) return {1.028819107691693, 1.0844840633435731, 0.95005394395330411, 0.06};
        else return {1.0251293052049739, 1.090937328507505, 0.97719203076543959, 0.03};
    } else {
        if constexpr (D == 1) return {1.0023806808482307, 1.2969124653319519, 0.97789922782278738, 0.03};
        else if constexpr (D == 2) return {1.0086797265280933, 1.294394641213275, 0.97511003502128524, 0.03};
        else return {1.0086815202443862, 1.2962596351377811, 0.98446572613619221, 0.03};
    }
}

}  // namespace

TEST_CASE_TEMPLATE("kernels: lattice ratios at the default h_factor", K, RSPH_ALL_KERNELS) {
    CAPTURE(K::name);
    constexpr int D = K::dimension;
    const auto got = lattice_ratios<K>(K::default_h_factor);
    const Expected want = expected_lattice<K>();
    CHECK(got.ratio == doctest::Approx(want.ratio).epsilon(1e-10));
    CHECK(got.h_over_dx == doctest::Approx(want.h_over_dx).epsilon(1e-10));
    CHECK(got.gradient == doctest::Approx(want.gradient).epsilon(1e-10));
    // h = h_factor (m / rho)^(1/D) with rho = ratio (unit spacing and mass)
    CHECK(got.h_over_dx == doctest::Approx(K::default_h_factor * std::pow(got.ratio, -1.0 / D)).epsilon(1e-12));
    CHECK(std::abs(got.ratio - 1.0) < 0.03);
    CHECK(std::abs(got.gradient - 1.0) < want.gradient_tolerance);
}

// The SPH gradient of a linear field f = g . x + c on a 1D/2D lattice of unit spacing and mass,
// sum_b (m_b / rho_b) (f_b - f_a) grad_a W_ab, with rho summed over the lattice and h the
// consistent one: g times lattice_ratios' `gradient`, in every component (the lattice's symmetry
// cancels the cross terms). The gradient uses the precomputed-factor form the pair stages use.
TEST_CASE_TEMPLATE("kernels: lattice gradient of a linear field is the slope times the gradient ratio", K,
                   GaussianKernel<1>, GaussianKernel<2>, CubicSplineKernel<1>, CubicSplineKernel<2>,
                   WendlandC2Kernel<1>, WendlandC2Kernel<2>, WendlandC4Kernel<1>, WendlandC4Kernel<2>) {
    CAPTURE(K::name);
    constexpr int D = K::dimension;
    const auto lr = lattice_ratios<K>(K::default_h_factor);
    const double h = lr.h_over_dx, inv_h = 1.0 / h, factor = K::grad_factor(h);
    const int n = static_cast<int>(std::ceil(K::support(h)));
    const double g[2] = {0.7, -1.9}, c = 3.25;
    const double xa[2] = {5.0, -2.0};  // particle a, on the lattice
    auto field = [&](const double* x) { return c + g[0] * x[0] + (D == 2 ? g[1] * x[1] : 0.0); };

    // rho = sum_b m_b W(r_ab): the same at every lattice point
    double rho = 0.0;
    for (int i = -n; i <= n; ++i)
        for (int j = (D == 2 ? -n : 0); j <= (D == 2 ? n : 0); ++j) rho += K::w(std::sqrt(double(i * i + j * j)), h);
    CHECK(rho == doctest::Approx(lr.ratio).epsilon(1e-13));

    double grad[2] = {0.0, 0.0};
    for (int i = -n; i <= n; ++i) {
        for (int j = (D == 2 ? -n : 0); j <= (D == 2 ? n : 0); ++j) {
            if (i == 0 && j == 0) continue;
            const double xb[2] = {xa[0] + i, xa[1] + j};
            const double dx[2] = {xa[0] - xb[0], xa[1] - xb[1]};  // x_a - x_b
            const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1]);
            const double dwdr = K::dw_dr(r, inv_h, factor);
            for (int d = 0; d < D; ++d) grad[d] += (1.0 / rho) * (field(xb) - field(xa)) * dwdr * dx[d] / r;
        }
    }
    for (int d = 0; d < D; ++d) {
        CAPTURE(d);
        CHECK(std::abs(grad[d] - g[d] * lr.gradient) < 1e-12);
    }
}
