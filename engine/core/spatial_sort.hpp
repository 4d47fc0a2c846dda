#pragma once
// Keep particles in Morton (Z-order) of cells about one kernel support wide, so that a particle's
// neighbours sit close to it in memory and the neighbour loops stream through the arrays. The key
// is (interleaved cell coordinates, id): a total order, so the result does not depend on the sort
// algorithm or the thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <tbb/parallel_sort.h>

#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace rsph {

namespace detail {

// Spread the low bits of v so that D-dimensional coordinates interleave.
template <int D>
std::uint64_t spread_bits(std::uint64_t v) {
    if constexpr (D == 1) {
        return v;
    } else if constexpr (D == 2) {
        v &= 0xffffffffULL;
        v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
        v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
        v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
        v = (v | (v << 2)) & 0x3333333333333333ULL;
        v = (v | (v << 1)) & 0x5555555555555555ULL;
        return v;
    } else {
        v &= 0x1fffffULL;
        v = (v | (v << 32)) & 0x1f00000000ffffULL;
        v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
        v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
        v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
        v = (v | (v << 2)) & 0x1249249249249249ULL;
        return v;
    }
}

}  // namespace detail

template <int D>
std::uint64_t morton_key(const Vec<D>& x, const Vec<D>& lo, double cell) {
    constexpr int bits = D == 1 ? 63 : (D == 2 ? 31 : 21);
    const double max_cell = std::ldexp(1.0, bits) - 1.0;
    std::uint64_t key = 0;
    for (int k = 0; k < D; ++k) {
        const double c = std::clamp(std::floor((x[k] - lo[k]) / cell), 0.0, max_cell);
        key |= detail::spread_bits<D>(static_cast<std::uint64_t>(c)) << k;
    }
    return key;
}

// One particle's place in the order: its key, its id (the tie-break) and its index before.
struct MortonEntry {
    std::uint64_t key, id;
    std::uint32_t index;
};

// The particles in (Morton key of the cell of size `cell` above the corner `lo`, id) order.
template <int D>
std::vector<MortonEntry> morton_order(const Particles<D>& p, const Vec<D>& lo, double cell) {
    std::vector<MortonEntry> order(p.size());
    parallel_for(p.size(), [&](std::size_t i) {
        order[i] = {morton_key<D>(p.x[i], lo, cell), p.id[i], static_cast<std::uint32_t>(i)};
    });
    tbb::parallel_sort(order.begin(), order.end(), [](const MortonEntry& a, const MortonEntry& b) {
        return a.key != b.key ? a.key < b.key : a.id < b.id;
    });
    return order;
}

// Reorder every array of `p` into Morton order of cells of size `cell`.
template <int D>
void spatial_sort(Particles<D>& p, double cell) {
    const std::size_t n = p.size();
    if (n < 2) return;
    Vec<D> lo = p.x[0];
    for (std::size_t i = 1; i < n; ++i) lo = lo.cwiseMin(p.x[i]);
    const std::vector<MortonEntry> order = morton_order(p, lo, cell);
    p.for_each_array([&](auto& arr) {
        using A = std::remove_reference_t<decltype(arr)>;
        A sorted(n);
        parallel_for(n, [&](std::size_t j) { sorted[j] = arr[order[j].index]; });
        arr.swap(sorted);
    });
    ++p.generation;
}

}  // namespace rsph
