// The truncated Gaussian kernel, eqs. (19)-(20): unit integral over its 3h support in 1, 2 and 3
// dimensions, compact support, derivatives that match finite differences, and the central value.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <vector>

#include "kernels/gaussian.hpp"

using rsph::GaussianKernel;

namespace {

constexpr double pi = std::numbers::pi;

// Surface of the unit sphere in D dimensions: 2, 2 pi, 4 pi.
template <int D>
double sphere_surface() {
    if constexpr (D == 1) return 2.0;
    else if constexpr (D == 2) return 2.0 * pi;
    else return 4.0 * pi;
}

// integral of w over |x| <= 3h in D dimensions, by composite Simpson in r with the surface factor.
// w jumps to 0 at r = 3h (the truncation); the last node takes the value from inside, so the
// result does not depend on whether w(3h, h) itself is counted in or out.
template <int D>
double integral(double h, int intervals) {
    const double R = GaussianKernel<D>::support(h);
    const double step = R / intervals;
    double sum = 0.0;
    for (int k = 0; k <= intervals; ++k) {
        const double r = k == intervals ? std::nextafter(R, 0.0) : k * step;
        const double f = GaussianKernel<D>::w(r, h) * sphere_surface<D>() * std::pow(r, D - 1);
        const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        sum += weight * f;
    }
    return sum * step / 3.0;
}

template <int D>
void check_integral() {
    for (double h : {1.0, 0.37, 2.5}) {
        CAPTURE(h);
        REQUIRE(GaussianKernel<D>::w(std::nextafter(GaussianKernel<D>::support(h), 0.0), h) > 0.0);
        CHECK(std::abs(integral<D>(h, 20000) - 1.0) < 1e-8);
    }
}

template <int D>
void check_support() {
    for (double h : {0.01, 0.3, 1.0, 7.0}) {
        CAPTURE(h);
        CHECK(GaussianKernel<D>::support(h) == 3.0 * h);
        for (double q : {3.0 * (1.0 + 1e-12), 3.001, 3.5, 10.0, 1e6}) {
            CAPTURE(q);
            CHECK(GaussianKernel<D>::w(q * h, h) == 0.0);
            CHECK(GaussianKernel<D>::dw_dr(q * h, h) == 0.0);
            CHECK(GaussianKernel<D>::dw_dh(q * h, h) == 0.0);
        }
        // just inside the support the kernel is still positive (truncation, not a taper)
        CHECK(GaussianKernel<D>::w(2.999 * h, h) > 0.0);
    }
}

// Central differences, step 1e-5 of the scale: truncation error ~1e-10, rounding ~1e-11.
template <int D>
void check_derivatives() {
    for (double h : {0.05, 1.0, 3.7}) {
        for (double q : {0.0, 0.1, 0.5, 0.7071, 1.0, 1.3, 2.0, 2.5, 2.9}) {
            CAPTURE(h);
            CAPTURE(q);
            const double r = q * h;
            const double scale = GaussianKernel<D>::w(0.0, h) / h;  // size of the derivatives
            const double dr = 1e-5 * h;
            if (r >= dr) {
                const double fd = (GaussianKernel<D>::w(r + dr, h) - GaussianKernel<D>::w(r - dr, h)) / (2.0 * dr);
                CHECK(std::abs(GaussianKernel<D>::dw_dr(r, h) - fd) < 1e-8 * scale);
            } else {
                CHECK(GaussianKernel<D>::dw_dr(r, h) == 0.0);  // flat at the centre
            }
            const double dh = 1e-5 * h;
            const double fdh = (GaussianKernel<D>::w(r, h + dh) - GaussianKernel<D>::w(r, h - dh)) / (2.0 * dh);
            CHECK(std::abs(GaussianKernel<D>::dw_dh(r, h) - fdh) < 1e-8 * scale);
        }
    }
}

// The truncated normalisation against the untruncated one 1/(h sqrt(pi))^D.
template <int D>
double expected_norm() {
    const double tail = std::exp(-9.0);
    if constexpr (D == 1) return 1.0 / (std::sqrt(pi) * std::erf(3.0));
    else if constexpr (D == 2) return 1.0 / (pi * (1.0 - tail));
    else return 1.0 / (std::pow(pi, 1.5) * std::erf(3.0) - 6.0 * pi * tail);
}

template <int D>
void check_centre() {
    const double n = GaussianKernel<D>::norm();
    CHECK(std::abs(n / expected_norm<D>() - 1.0) < 1e-14);
    // The truncation raises the norm slightly above the untruncated value, by < 1e-3.
    const double untruncated = 1.0 / std::pow(std::sqrt(pi), D);
    CHECK(n > untruncated);
    CHECK(n / untruncated - 1.0 < 1e-3);
    for (double h : {0.02, 1.0, 4.5}) {
        CAPTURE(h);
        CHECK(std::abs(GaussianKernel<D>::w(0.0, h) / (n / std::pow(h, D)) - 1.0) < 1e-14);
    }
}

}  // namespace

TEST_CASE_TEMPLATE("gaussian kernel: unit integral over the 3h support", K, GaussianKernel<1>, GaussianKernel<2>,
                   GaussianKernel<3>) {
    check_integral<K::dimension>();
}

TEST_CASE_TEMPLATE("gaussian kernel: zero beyond 3h", K, GaussianKernel<1>, GaussianKernel<2>, GaussianKernel<3>) {
    check_support<K::dimension>();
}

TEST_CASE_TEMPLATE("gaussian kernel: dw_dr and dw_dh match finite differences", K, GaussianKernel<1>,
                   GaussianKernel<2>, GaussianKernel<3>) {
    check_derivatives<K::dimension>();
}

TEST_CASE_TEMPLATE("gaussian kernel: central value is norm()/h^D", K, GaussianKernel<1>, GaussianKernel<2>,
                   GaussianKernel<3>) {
    check_centre<K::dimension>();
}

TEST_CASE("gaussian kernel: 1D truncation correction is 1/erf(3)") {
    const double untruncated = 1.0 / std::sqrt(pi);
    CHECK(std::abs(GaussianKernel<1>::norm() / untruncated - 1.0 / std::erf(3.0)) < 1e-14);
    // ~2.2e-5: eq. (19)'s normalisation would be off by this much
    CHECK(GaussianKernel<1>::norm() / untruncated - 1.0 > 2e-5);
    CHECK(GaussianKernel<1>::norm() / untruncated - 1.0 < 2.5e-5);
}

TEST_CASE_TEMPLATE("gaussian kernel: dw_dr with precomputed factors equals dw_dr", K, GaussianKernel<1>,
                   GaussianKernel<2>, GaussianKernel<3>) {
    for (double h : {0.05, 1.0, 3.7}) {
        const double inv_h = 1.0 / h, factor = K::grad_factor(h);
        for (double q : {0.0, 0.1, 0.5, 1.0, 2.0, 2.9, 2.999, 3.0001, 4.0}) {
            CAPTURE(h);
            CAPTURE(q);
            const double r = q * h, want = K::dw_dr(r, h), got = K::dw_dr(r, inv_h, factor);
            if (q > 3.0) {
                CHECK(got == 0.0);
            } else {
                CHECK(std::abs(got - want) <= 1e-14 * std::abs(K::dw_dr(h / std::sqrt(2.0), h)));
            }
        }
    }
}

TEST_CASE_TEMPLATE("gaussian kernel: w_and_dw_dh with precomputed factors equals w and dw_dh", K, GaussianKernel<1>,
                   GaussianKernel<2>, GaussianKernel<3>) {
    for (double h : {0.05, 1.0, 3.7}) {
        const double inv_h = 1.0 / h, w0 = K::norm() / K::hpow(h);
        for (double q : {0.0, 0.1, 0.5, 1.0, 2.0, 2.9, 3.0001, 4.0}) {
            CAPTURE(h);
            CAPTURE(q);
            double w, dwdh;
            K::w_and_dw_dh(q * h, inv_h, w0, w, dwdh);
            CHECK(std::abs(w - K::w(q * h, h)) <= 1e-14 * K::w(0.0, h));
            CHECK(std::abs(dwdh - K::dw_dh(q * h, h)) <= 1e-13 * K::w(0.0, h) / h);
            if (q > 3.0) CHECK((w == 0.0 && dwdh == 0.0));
        }
    }
}

// The kernel's own exp (kernels/kernel_exp.hpp) against glibc's on the kernel's whole range
// [-9, 0] and a little beyond (candidates past the support are evaluated, then masked).
TEST_CASE("kernel: kernel_exp is within 2 ulp of std::exp on [-12, 0]") {
    std::int64_t worst = 0;
    const int n = 400000;
    for (int i = 0; i <= n; ++i) {
        const double x = -12.0 * i / n;
        const std::int64_t d = std::bit_cast<std::int64_t>(rsph::kernel_exp(x)) - std::bit_cast<std::int64_t>(std::exp(x));
        worst = std::max(worst, d < 0 ? -d : d);
    }
    CHECK(worst <= 2);
    CHECK(rsph::kernel_exp(0.0) == 1.0);
    CHECK(rsph::kernel_exp(-700.0) == doctest::Approx(std::exp(-700.0)).epsilon(1e-14));
    // far beyond the support (extras of a much larger h): tiny and finite, so 0 x it stays 0
    for (const double x : {-701.0, -1e4, -1e9, -4e15}) {
        CAPTURE(x);
        CHECK(rsph::kernel_exp(x) > 0.0);
        CHECK(rsph::kernel_exp(x) < 1e-300);
    }
    CHECK(rsph::kernel_exp(-9.0) == doctest::Approx(std::exp(-9.0)).epsilon(1e-15));
}

// The array form that the density sums use: the scalar kernel's values, and exactly 0 (never NaN)
// for candidates far beyond the support, as a much larger neighbour's extras can be (q >> 3).
TEST_CASE("kernel: array form of w and dw/dh equals the scalar one, 0 beyond the support") {
    using K = rsph::GaussianKernel<3>;
    const double h = 0.7, inv_h = 1.0 / h, w0 = K::norm() / K::hpow(h);
    const std::vector<double> r = {0.0, 0.3, 1.1, 2.0, 2.1 - 1e-12, 2.1, 2.1 + 1e-12, 5.0, 1e3, 1e7};
    std::vector<double> w(r.size()), d(r.size());
    K::w_and_dw_dh(r.data(), r.size(), inv_h, w0, w.data(), d.data());
    for (std::size_t k = 0; k < r.size(); ++k) {
        CAPTURE(r[k]);
        double ws, ds;
        K::w_and_dw_dh(r[k], inv_h, w0, ws, ds);
        CHECK(w[k] == ws);
        CHECK(d[k] == ds);
        if (r[k] * inv_h > K::support_factor) {
            CHECK(w[k] == 0.0);
            CHECK(d[k] == 0.0);
        }
    }
}

// The array form of w that the outlet ghosts' means use: bitwise w(r, h) at every distance.
TEST_CASE_TEMPLATE("gaussian kernel: array form of w equals the scalar w", K, GaussianKernel<1>, GaussianKernel<2>,
                   GaussianKernel<3>) {
    const double h = 0.7;
    const std::vector<double> r = {0.0, 0.3, 1.1, 2.0, 2.1 - 1e-12, 2.1, 2.1 + 1e-12, 5.0, 1e3, 1e7};
    std::vector<double> w(r.size());
    K::w(r.data(), r.size(), h, w.data());
    for (std::size_t k = 0; k < r.size(); ++k) {
        CAPTURE(r[k]);
        CHECK(w[k] == K::w(r[k], h));
    }
}
