#pragma once
// Particles as bytes for the exchanges between ranks: every array of Particles (in
// for_each_array's order, so a copy carries the full state) for a list of indices, with the
// extra per-particle arrays the decomposition keeps beside them.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "core/particles.hpp"

namespace rsph {

namespace detail {

template <class T>
void put(std::vector<char>& buf, const T& v) {
    // plain values and Eigen's fixed-size vectors: bytes copy them
    const std::size_t at = buf.size();
    buf.resize(at + sizeof(T));
    std::memcpy(buf.data() + at, &v, sizeof(T));
}

template <class T>
T take(const std::vector<char>& buf, std::size_t& at) {
    if (at + sizeof(T) > buf.size()) throw std::runtime_error("particle buffer shorter than its records");
    T v;
    std::memcpy(static_cast<void*>(&v), buf.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}

}  // namespace detail

// Append the particles `idx` of p (every array), then each extra array's values at idx.
template <int D, class... Extra>
void pack_particles(std::vector<char>& buf, Particles<D>& p, const std::vector<std::uint32_t>& idx,
                    const std::vector<Extra>&... extra) {
    std::size_t bytes = sizeof(std::uint64_t);
    p.for_each_array([&](auto& arr) { bytes += idx.size() * sizeof(arr[0]); });
    ((bytes += idx.size() * sizeof(Extra)), ...);
    std::size_t at = buf.size();
    buf.resize(at + bytes);
    const std::uint64_t n = idx.size();
    std::memcpy(buf.data() + at, &n, sizeof n);
    at += sizeof n;
    auto copy = [&](const auto& arr) {
        constexpr std::size_t size = sizeof(arr[0]);
        for (const std::uint32_t i : idx) {
            std::memcpy(buf.data() + at, static_cast<const void*>(&arr[i]), size);
            at += size;
        }
    };
    p.for_each_array(copy);
    (copy(extra), ...);
}

// Append the particles of one packed record to p and to the extra arrays; returns how many.
template <int D, class... Extra>
std::size_t unpack_particles(const std::vector<char>& buf, std::size_t& at, Particles<D>& p, std::vector<Extra>&... extra) {
    const auto n = static_cast<std::size_t>(detail::take<std::uint64_t>(buf, at));
    const std::size_t base = p.size();
    p.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        arr.resize(base + n);
        for (std::size_t k = 0; k < n; ++k) arr[base + k] = detail::take<T>(buf, at);
    });
    (
        [&](auto& e) {
            using T = typename std::remove_reference_t<decltype(e)>::value_type;
            e.resize(base + n);
            for (std::size_t k = 0; k < n; ++k) e[base + k] = detail::take<T>(buf, at);
        }(extra),
        ...);
    ++p.generation;
    return n;
}

// Overwrite the particles at positions `at_idx` of p with one packed record (same count).
template <int D>
void unpack_into(const std::vector<char>& buf, Particles<D>& p, const std::vector<std::uint32_t>& at_idx) {
    std::size_t at = 0;
    const auto n = static_cast<std::size_t>(detail::take<std::uint64_t>(buf, at));
    if (n != at_idx.size()) throw std::runtime_error("halo refresh: a record of the wrong length");
    p.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        for (const std::uint32_t i : at_idx) arr[i] = detail::take<T>(buf, at);
    });
}

}  // namespace rsph
