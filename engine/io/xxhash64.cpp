#include "io/xxhash64.hpp"

#include <bit>
#include <cstring>

namespace rsph::io {

namespace {

constexpr std::uint64_t prime1 = 0x9E3779B185EBCA87ULL;
constexpr std::uint64_t prime2 = 0xC2B2AE3D27D4EB4FULL;
constexpr std::uint64_t prime3 = 0x165667B19E3779F9ULL;
constexpr std::uint64_t prime4 = 0x85EBCA77C2B2AE63ULL;
constexpr std::uint64_t prime5 = 0x27D4EB2F165667C5ULL;

// The specification reads its input as little-endian words.
std::uint64_t read64(const unsigned char* p) {
    std::uint64_t v;
    std::memcpy(&v, p, sizeof v);
    if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
    return v;
}

std::uint32_t read32(const unsigned char* p) {
    std::uint32_t v;
    std::memcpy(&v, p, sizeof v);
    if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
    return v;
}

std::uint64_t round(std::uint64_t acc, std::uint64_t lane) {
    acc += lane * prime2;
    acc = std::rotl(acc, 31);
    return acc * prime1;
}

std::uint64_t merge(std::uint64_t acc, std::uint64_t lane) {
    acc ^= round(0, lane);
    return acc * prime1 + prime4;
}

}  // namespace

std::uint64_t xxh64(const void* data, std::size_t bytes, std::uint64_t seed) {
    // An empty span may come with a null pointer (an empty vector's data()); null + 0 is
    // undefined in C, and clang's pointer-overflow check reports it: hash from a valid address.
    static constexpr unsigned char nothing = 0;
    const auto* p = bytes == 0 ? &nothing : static_cast<const unsigned char*>(data);
    const unsigned char* const end = p + bytes;
    std::uint64_t h;
    if (bytes >= 32) {
        // four independent lanes of 8 bytes per 32-byte stripe
        std::uint64_t v1 = seed + prime1 + prime2, v2 = seed + prime2, v3 = seed, v4 = seed - prime1;
        const unsigned char* const last_stripe = end - 32;
        do {
            v1 = round(v1, read64(p));
            v2 = round(v2, read64(p + 8));
            v3 = round(v3, read64(p + 16));
            v4 = round(v4, read64(p + 24));
            p += 32;
        } while (p <= last_stripe);
        h = std::rotl(v1, 1) + std::rotl(v2, 7) + std::rotl(v3, 12) + std::rotl(v4, 18);
        h = merge(h, v1);
        h = merge(h, v2);
        h = merge(h, v3);
        h = merge(h, v4);
    } else {
        h = seed + prime5;
    }
    h += static_cast<std::uint64_t>(bytes);
    for (; p + 8 <= end; p += 8) h = std::rotl(h ^ round(0, read64(p)), 27) * prime1 + prime4;
    if (p + 4 <= end) {
        h = std::rotl(h ^ (static_cast<std::uint64_t>(read32(p)) * prime1), 23) * prime2 + prime3;
        p += 4;
    }
    for (; p < end; ++p) h = std::rotl(h ^ (*p * prime5), 11) * prime1;
    h ^= h >> 33;
    h *= prime2;
    h ^= h >> 29;
    h *= prime3;
    h ^= h >> 32;
    return h;
}

}  // namespace rsph::io
