#pragma once
// The interacting pairs: every unordered (a, b) with |x_ab| < support(max(h_a, h_b)), stored once.
//
// Canonical orientation: in each pair `left` is the particle with the lower ID and `right` the one
// with the higher ID. Eq. (26)'s axis points from left (b) to right (a), so a pair's Riemann
// problem, and the point RSPH samples, are the same whichever particle looks at it.
//
// Each pair is emitted by its "owner", the particle with the larger h (ties: lower index), from
// the owner's candidate list: its radius is at least support(h_owner) = support(max h), so no pair
// is missed and none is found twice. A CSR index then lists, per particle, its pairs in ascending
// pair order, which fixes the summation order of every accumulation.
#include <atomic>
#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/candidates.hpp"

namespace rsph {

struct PairList {
    std::vector<std::uint32_t> left, right;  // particle indices, id[left] < id[right]
    std::vector<std::uint32_t> offset;       // per particle: its pairs are pair_of[offset[i] .. offset[i+1])
    std::vector<std::uint32_t> pair_of;

    std::size_t size() const { return left.size(); }
};

template <int D, class Kernel>
void build_pair_list(const Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& cand,
                     PairList& pairs) {
    const std::size_t n = parts.size();
    auto owns = [&](std::size_t a, std::size_t b) {
        return parts.h[a] > parts.h[b] || (parts.h[a] == parts.h[b] && a < b);
    };
    auto interacts = [&](std::size_t a, std::uint32_t b) {
        if (b == a || !owns(a, b)) return false;
        if (parts.kind[a] == ParticleKind::boundary && parts.kind[b] == ParticleKind::boundary) return false;
        const double r = box.displacement(parts.x[a], parts.x[b]).norm();
        return r < Kernel::support(parts.h[a]);
    };

    std::vector<std::uint32_t> owned(n + 1, 0);
    parallel_for(n, [&](std::size_t a) {
        std::uint32_t k = 0;
        for (std::uint32_t b : cand.list[a]) k += interacts(a, b) ? 1 : 0;
        owned[a + 1] = k;
    });
    std::partial_sum(owned.begin(), owned.end(), owned.begin());
    const std::size_t np = owned[n];
    pairs.left.resize(np);
    pairs.right.resize(np);
    parallel_for(n, [&](std::size_t a) {
        std::uint32_t k = owned[a];
        for (std::uint32_t b : cand.list[a]) {
            if (!interacts(a, b)) continue;
            const bool a_lower = parts.id[a] < parts.id[b];
            pairs.left[k] = a_lower ? static_cast<std::uint32_t>(a) : b;
            pairs.right[k] = a_lower ? b : static_cast<std::uint32_t>(a);
            ++k;
        }
    });

    // Per-particle CSR over pair indices.
    std::unique_ptr<std::atomic<std::uint32_t>[]> count(new std::atomic<std::uint32_t>[n]);
    for (std::size_t i = 0; i < n; ++i) count[i].store(0, std::memory_order_relaxed);
    parallel_for(np, [&](std::size_t k) {
        count[pairs.left[k]].fetch_add(1, std::memory_order_relaxed);
        count[pairs.right[k]].fetch_add(1, std::memory_order_relaxed);
    });
    pairs.offset.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) pairs.offset[i + 1] = pairs.offset[i] + count[i].load();
    for (std::size_t i = 0; i < n; ++i) count[i].store(pairs.offset[i], std::memory_order_relaxed);
    pairs.pair_of.resize(2 * np);
    parallel_for(np, [&](std::size_t k) {
        pairs.pair_of[count[pairs.left[k]].fetch_add(1, std::memory_order_relaxed)] = static_cast<std::uint32_t>(k);
        pairs.pair_of[count[pairs.right[k]].fetch_add(1, std::memory_order_relaxed)] = static_cast<std::uint32_t>(k);
    });
    // Slots were claimed in arbitrary order; sorting fixes the order for any thread count.
    parallel_for(n, [&](std::size_t i) {
        std::sort(pairs.pair_of.begin() + pairs.offset[i], pairs.pair_of.begin() + pairs.offset[i + 1]);
    });
}

}  // namespace rsph
