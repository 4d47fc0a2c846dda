// RSPH sample sequences (engine/riemann/sequence.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "riemann/sequence.hpp"

using rsph::riemann::sample_epsilon;
using rsph::riemann::SequenceKind;
using rsph::riemann::splitmix64;
using rsph::riemann::uniform_from_counter;
using rsph::riemann::van_der_corput;

TEST_CASE("van der Corput: first eight base-2 values") {
    const double expected[] = {0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875, 0.0625};
    for (std::uint64_t n = 1; n <= 8; ++n) CHECK(van_der_corput(n) == expected[n - 1]);
    CHECK(van_der_corput(0) == 0.0);
}

TEST_CASE("van der Corput: other bases") {
    CHECK(van_der_corput(1, 3) == doctest::Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(van_der_corput(2, 3) == doctest::Approx(2.0 / 3.0).epsilon(1e-15));
    CHECK(van_der_corput(3, 3) == doctest::Approx(1.0 / 9.0).epsilon(1e-15));
    CHECK(van_der_corput(5, 3) == doctest::Approx(7.0 / 9.0).epsilon(1e-15));  // 5 = 12_3 -> 0.21_3
    CHECK(van_der_corput(7, 10) == doctest::Approx(0.7).epsilon(1e-15));
    CHECK(van_der_corput(123, 10) == doctest::Approx(0.321).epsilon(1e-15));
}

TEST_CASE("van der Corput: first 2^k base-2 values are exactly the grid j / 2^k") {
    constexpr int k = 10;
    std::vector<double> v;
    for (std::uint64_t n = 0; n < (1u << k); ++n) v.push_back(van_der_corput(n));
    std::sort(v.begin(), v.end());
    for (std::size_t j = 0; j < v.size(); ++j) CHECK(v[j] == static_cast<double>(j) / (1u << k));
}

TEST_CASE("van der Corput: values stay in [0, 1)") {
    const std::uint64_t big = std::numeric_limits<std::uint64_t>::max();
    for (unsigned base : {2u, 3u, 5u, 7u, 10u, 1000003u, std::numeric_limits<unsigned>::max()}) {
        CAPTURE(base);
        for (std::uint64_t n : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{12345}, big, big - 1, big / 3}) {
            const double q = van_der_corput(n, base);
            CHECK(q >= 0.0);
            CHECK(q < 1.0);
        }
        for (std::uint64_t n = 0; n < 5000; ++n) {
            const double q = van_der_corput(n, base);
            REQUIRE(q >= 0.0);
            REQUIRE(q < 1.0);
        }
    }
}

TEST_CASE("splitmix64: reference value and bijectivity on a sample") {
    CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);  // first output of SplitMix64 seeded with 0
    std::vector<std::uint64_t> h;
    for (std::uint64_t x = 0; x < 10000; ++x) h.push_back(splitmix64(x));
    std::sort(h.begin(), h.end());
    CHECK(std::adjacent_find(h.begin(), h.end()) == h.end());
}

TEST_CASE("uniform_from_counter: deterministic, on the 2^-53 grid, in [0, 1), mean 1/2") {
    CHECK(uniform_from_counter(42, 7) == uniform_from_counter(42, 7));
    CHECK(uniform_from_counter(42, 7) != uniform_from_counter(42, 8));
    CHECK(uniform_from_counter(42, 7) != uniform_from_counter(43, 7));
    constexpr int count = 100000;
    double sum = 0.0, sum2 = 0.0;
    for (std::uint64_t n = 0; n < count; ++n) {
        const double q = uniform_from_counter(2024, n);
        REQUIRE(q >= 0.0);
        REQUIRE(q < 1.0);
        const double scaled = q * 0x1.0p53;
        REQUIRE(scaled == std::floor(scaled));
        sum += q;
        sum2 += q * q;
    }
    const double mean = sum / count;
    CHECK(std::abs(mean - 0.5) < 0.005);                       // ~5 sigma (sigma = 0.29 / sqrt(1e5))
    CHECK(std::abs(sum2 / count - mean * mean - 1.0 / 12.0) < 0.002);  // variance of U(0, 1)
    // Neighbouring seeds give unrelated streams.
    int equal = 0;
    for (std::uint64_t n = 0; n < 1000; ++n) equal += uniform_from_counter(1, n) == uniform_from_counter(2, n);
    CHECK(equal == 0);
}

TEST_CASE("sample_epsilon: bounds, scaling and the van der Corput centre") {
    for (SequenceKind kind : {SequenceKind::van_der_corput, SequenceKind::uniform}) {
        for (double w : {1.0, 0.5, 2.5}) {
            for (std::uint64_t n = 0; n < 10000; ++n) {
                const double eps = sample_epsilon(kind, n, 99, w);
                REQUIRE(eps >= -w);
                REQUIRE(eps <= w);
            }
        }
    }
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 1, 0, 1.0) == 0.0);  // q = 1/2
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 2, 0, 1.0) == -0.5);
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 3, 0, 2.0) == 1.0);
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 0, 0, 1.0) == -1.0);
    // the seed offsets the van der Corput index: element n + seed
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 5, 1, 1.0) == sample_epsilon(SequenceKind::van_der_corput, 6, 0, 1.0));
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 5, 2, 1.0) == 2.0 * rsph::riemann::van_der_corput(7) - 1.0);
    CHECK(sample_epsilon(SequenceKind::van_der_corput, 5, 1, 1.0) != sample_epsilon(SequenceKind::van_der_corput, 5, 2, 1.0));
    CHECK(sample_epsilon(SequenceKind::uniform, 5, 1, 1.0) == 2.0 * uniform_from_counter(1, 5) - 1.0);
}

TEST_CASE("sequence kind names") {
    using rsph::riemann::parse_sequence_kind;
    for (SequenceKind k : {SequenceKind::van_der_corput, SequenceKind::uniform}) {
        const auto parsed = parse_sequence_kind(rsph::riemann::to_string(k));
        REQUIRE(parsed.has_value());
        CHECK(*parsed == k);
    }
    CHECK(rsph::riemann::to_string(SequenceKind::van_der_corput) == "van_der_corput");
    CHECK(rsph::riemann::to_string(SequenceKind::uniform) == "uniform");
    CHECK_FALSE(parse_sequence_kind("random").has_value());
    CHECK_FALSE(parse_sequence_kind("").has_value());
}
