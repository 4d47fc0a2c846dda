#pragma once
// Sample sequences for RSPH (paper sec. 3.2): every step draws one eps in [-w, w] shared by all
// pairs, and each pair samples its Riemann solution at x = eps |x_a - x_b| / 2. The paper follows
// Colella (1982) and uses the van der Corput sequence; a counter-based uniform stream is the
// random alternative. Both are pure functions of the step counter, so a restart needs only it.
#include <cassert>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

namespace rsph::riemann {

// Radical inverse of n in `base` (>= 2): the digits of n mirrored about the radix point,
// n = 1, 2, 3, 4, ... -> 1/2, 1/4, 3/4, 1/8, ... in base 2. Horner from the most significant
// digit keeps base 2 exact for n < 2^53; the result is always in [0, 1).
inline double van_der_corput(std::uint64_t n, unsigned base = 2) {
    assert(base >= 2);
    if (base < 2) return 0.0;
    unsigned digits[64];  // 64 base-2 digits at most
    int count = 0;
    for (; n > 0; n /= base) digits[count++] = static_cast<unsigned>(n % base);
    const double b = static_cast<double>(base);
    double q = 0.0;
    while (count > 0) q = (static_cast<double>(digits[--count]) + q) / b;
    // Rounding of (d + q)/b can reach 1 only for huge n in large bases; keep the half-open range.
    return q < 1.0 ? q : std::nextafter(1.0, 0.0);
}

// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix, used as a stateless hash.
inline std::uint64_t splitmix64(std::uint64_t x) {
    std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

namespace detail {
// Decorrelates consecutive counters before they meet the seed, so that seed ^ n patterns
// (e.g. seeds differing in low bits) do not map onto each other's streams.
inline std::uint64_t mix_counter(std::uint64_t n) { return splitmix64(n ^ 0xd1b54a32d192ed03ULL); }
}  // namespace detail

// n-th uniform number of stream `seed`, in [0, 1): the top 53 bits of a 64-bit hash, which makes it
// exact, platform-independent and free of state.
inline double uniform_from_counter(std::uint64_t seed, std::uint64_t n) {
    return static_cast<double>(splitmix64(seed ^ detail::mix_counter(n)) >> 11) * 0x1.0p-53;
}

enum class SequenceKind { van_der_corput, uniform };

// Accepts exactly the names to_string() gives ("van_der_corput", "uniform").
inline std::optional<SequenceKind> parse_sequence_kind(std::string_view name) {
    if (name == "van_der_corput") return SequenceKind::van_der_corput;
    if (name == "uniform") return SequenceKind::uniform;
    return std::nullopt;
}

inline std::string_view to_string(SequenceKind kind) {
    switch (kind) {
        case SequenceKind::van_der_corput: return "van_der_corput";
        case SequenceKind::uniform: return "uniform";
    }
    return "unknown";
}

// eps = w (2 q - 1) in [-w, w) from the n-th element q of the chosen sequence. The van der Corput
// sequence is deterministic; `seed` offsets its index (element n + seed), so that runs with
// different seeds sample differently while seed 0 is the paper's sequence (n = 1 gives q = 1/2,
// eps = 0: the pair's midpoint, which is GSPH's star state unless a rarefaction fan straddles
// x/t = 0).
inline double sample_epsilon(SequenceKind kind, std::uint64_t n, std::uint64_t seed, double w) {
    const double q = kind == SequenceKind::van_der_corput ? van_der_corput(n + seed) : uniform_from_counter(seed, n);
    return w * (2.0 * q - 1.0);
}

}  // namespace rsph::riemann
