#pragma once
// XXH64, Yann Collet's 64-bit xxHash (the algorithm of github.com/Cyan4973/xxHash,
// doc/xxhash_spec.md): the checksum of each section of a checkpoint (io/checkpoint.hpp). It
// catches any flipped bit and any change of a section's length, at memory speed (several GB/s on
// one core, against about 1 GB/s for a byte-wise FNV-1a or CRC-64), so verifying a checkpoint of
// 10^6 particles takes a few tens of milliseconds. It guards against damage, not against a
// forger: it is not a cryptographic hash.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace rsph::io {

std::uint64_t xxh64(const void* data, std::size_t bytes, std::uint64_t seed = 0);
inline std::uint64_t xxh64(std::string_view s) { return xxh64(s.data(), s.size()); }

}  // namespace rsph::io
