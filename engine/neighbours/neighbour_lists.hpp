#pragma once
// Interaction lists: after the density stage each particle's candidate list is turned, in place,
// into its list of partners: every b != a with |x_ab| < support(max(h_a, h_b)), exactly once
// (pairs of two prescribed, non-fluid particles excluded). Both particles of a pair list each other.
//
// a's candidates cover support(h_a) * margin. A partner b whose larger support reaches a while
// a's candidate radius did not reach b (h_b well above h_a: shocks, contacts) is an "extra", found
// from b's side and appended to a's list. Extras are sorted, so the lists, and every sum over
// them, are the same for any thread count.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/candidates.hpp"

namespace rsph {

struct NeighbourStats {
    std::size_t interactions = 0;  // sum of list lengths (2 x pairs)
    std::size_t extras = 0;        // entries found only from the partner's side
};

// `visit(a, b, dx_ab, r)` is called for every entry of a's final list, from the task that owns a,
// so a stage that needs each pair's geometry once (the signal speed) can ride on this pass.
struct NoVisit {
    template <class... T>
    void operator()(const T&...) const {}
};

template <int D, class Kernel, class Visit = NoVisit>
NeighbourStats finalise_neighbour_lists(const Particles<D>& parts, const Box<D>& box, NeighbourCandidates& cand,
                                        Visit&& visit = {}) {
    const std::size_t n = parts.size();
    auto both_boundary = [&](std::size_t a, std::size_t b) {
        return parts.kind[a] != ParticleKind::fluid && parts.kind[b] != ParticleKind::fluid;
    };

    // 1. extras (a <- b): b reaches a with its own support, a's candidates miss b.
    tbb::enumerable_thread_specific<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found;
    parallel_for(n, [&](std::size_t b) {
        const double support_b = Kernel::support(parts.h[b]);
        for (std::uint32_t a : cand.list[b]) {
            // Safely inside a's query radius (allowing for the tree's own rounding): a has b.
            if (support_b < cand.radius[a] * (1.0 - 1e-9)) continue;
            if (a == b || both_boundary(a, b)) continue;
            if (!(box.displacement(parts.x[a], parts.x[b]).norm() < support_b)) continue;
            const auto& la = cand.list[a];
            if (std::find(la.begin(), la.end(), static_cast<std::uint32_t>(b)) == la.end())
                found.local().emplace_back(a, static_cast<std::uint32_t>(b));
        }
    });
    std::vector<std::pair<std::uint32_t, std::uint32_t>> extras;
    for (auto& v : found) extras.insert(extras.end(), v.begin(), v.end());
    std::sort(extras.begin(), extras.end());

    // 2. filter each candidate list in place, then append its extras.
    parallel_for(n, [&](std::size_t a) {
        auto& l = cand.list[a];
        std::size_t k = 0;
        for (std::uint32_t b : l) {
            if (b == a || both_boundary(a, b)) continue;
            const Vec<D> dx = box.displacement(parts.x[a], parts.x[b]);
            const double r = dx.norm();
            if (r < Kernel::support(std::max(parts.h[a], parts.h[b]))) {
                l[k++] = b;
                visit(a, b, dx, r);
            }
        }
        l.resize(k);
        auto first = std::lower_bound(extras.begin(), extras.end(), std::make_pair(static_cast<std::uint32_t>(a), 0u));
        for (; first != extras.end() && first->first == a; ++first) {
            const std::uint32_t b = first->second;
            l.push_back(b);
            const Vec<D> dx = box.displacement(parts.x[a], parts.x[b]);
            visit(a, b, dx, dx.norm());
        }
    });

    NeighbourStats st;
    st.extras = extras.size();
    for (std::size_t a = 0; a < n; ++a) st.interactions += cand.list[a].size();
    return st;
}

}  // namespace rsph
