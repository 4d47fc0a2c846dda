#pragma once
// exp(x) for the Gaussian kernel's argument x = -q^2 in [-9, 0] (q <= 3), as a polynomial the
// compiler can vectorise (no call, no table, no branch), within 2 ulp of glibc's exp there (unit
// test). Cody-Waite reduction x = k ln 2 + r with |r| <= ln 2 / 2 (ln 2 split so that k ln2_hi is
// exact), e^r by its Taylor polynomial of degree 13 (truncation below 5e-18) in Estrin's form
// (short dependency chains), and 2^k added to the exponent bits. Valid up to x = 700. Below -700
// the argument is taken as -700 (to within 0.5 for x >= -4.5e15, i.e. q < 6.7e7): the kernel's
// array form evaluates far candidates before masking them, and the exponent bits of a huge
// negative x would give inf or NaN, which the mask's 0 would keep as NaN.
#include <bit>
#include <cstdint>

namespace rsph {

inline double kernel_exp(double x) {
    const double below = x < -700.0 ? 1.0 : 0.0;
    x += below * (-700.0 - x);  // a clamp the vectoriser takes (std::max it does not)
    constexpr double log2e = 1.4426950408889634074;
    constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer held in the low mantissa bits
    const double kd = x * log2e + shifter;
    const double k = kd - shifter;
    const double r = (x - k * ln2_hi) - k * ln2_lo;
    constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720, c7 = 1.0 / 5040,
                     c8 = 1.0 / 40320, c9 = 1.0 / 362880, c10 = 1.0 / 3628800, c11 = 1.0 / 39916800,
                     c12 = 1.0 / 479001600, c13 = 1.0 / 6227020800;
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double p01 = 1.0 + r, p23 = c2 + c3 * r, p45 = c4 + c5 * r, p67 = c6 + c7 * r, p89 = c8 + c9 * r,
                 p1011 = c10 + c11 * r, p1213 = c12 + c13 * r;
    const double p03 = p01 + p23 * r2, p47 = p45 + p67 * r2, p811 = p89 + p1011 * r2;
    const double p07 = p03 + p47 * r4, p813 = p811 + p1213 * r4;
    const double p = p07 + p813 * r8;
    const std::int64_t two_k = (std::bit_cast<std::int64_t>(kd) - std::bit_cast<std::int64_t>(shifter)) << 52;
    return std::bit_cast<double>(std::bit_cast<std::int64_t>(p) + two_k);
}

}  // namespace rsph
