#pragma once
// Interactions: the partners of a are the b != a in a's candidate list with
// |x_ab|^2 < support(max(h_a, h_b))^2, pairs of two prescribed (non-fluid) particles excluded. The
// test is symmetric to the last bit (the minimum-image displacement is exactly antisymmetric), so
// a and b agree on whether they interact; loops over partners apply it on the fly
// (for_each_partner), and candidates that do not interact are skipped.
//
// a's candidates cover support(h_a) (with the skin of candidates.hpp). A partner b whose larger
// support reaches a while a's list does not hold b (h_b well above h_a: shocks, contacts) is an
// "extra", found from b's side and inserted into a's list, so that every interacting pair is in
// both lists. Lists stay ascending, so the loops over them, and every sum, are the same for any
// thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/vector_clones.hpp"
#include "neighbours/candidates.hpp"

namespace rsph {

struct NeighbourStats {
    std::size_t interactions = 0;  // partner entries over all particles (2 x pairs)
    std::size_t extras = 0;        // entries inserted this step, found from the partner's side
};

// The partner test, symmetric to the last bit: |x_ab|^2 < support(max(h_a, h_b))^2. Written as
// a select, so that loops over candidates that apply it vectorise (stages/pairs_pass.hpp).
template <class Kernel>
bool within_support(double r2, double ha, double hb) {
    const double s = Kernel::support(std::max(ha, hb));
    return r2 < s * s;
}

// Two prescribed (non-fluid) particles do not interact: their states are set, not evolved.
inline bool may_interact(ParticleKind a, ParticleKind b) {
    return a == ParticleKind::fluid || b == ParticleKind::fluid;
}

// Where a visitor reads a particle's position, smoothing length, velocity and sound speed: the
// particle arrays, or per-particle records that copy them (PackedPartners, stages/partner_state.hpp).
template <int D>
struct ArrayPartners {
    const Particles<D>& parts;
    const Vec<D>& x(std::size_t j) const { return parts.x[j]; }
    double h(std::size_t j) const { return parts.h[j]; }
    const Vec<D>& v(std::size_t j) const { return parts.v[j]; }
    double c(std::size_t j) const { return parts.c[j]; }
};

// f(j, dx, r) with dx = x_i - x_j (minimum image) and r = |dx|, for every partner j of i in
// ascending j.
template <int D, class Kernel, class F>
void for_each_partner(const Particles<D>& parts, const Box<D>& box, const std::vector<std::uint32_t>& list,
                      std::size_t i, F&& f) {
    const auto& kind = parts.kind;
    const double hi = parts.h[i];
    const Vec<D> xi = parts.x[i];
    for (const std::uint32_t j : list) {
        if (j == i || !may_interact(kind[i], kind[j])) continue;
        const Vec<D> dx = box.displacement(xi, parts.x[j]);
        const double r2 = dx.squaredNorm();
        if (!within_support<Kernel>(r2, hi, parts.h[j])) continue;  // the square root only for partners
        f(j, dx, std::sqrt(r2));
    }
}

// A stage that needs a maximum over each particle's pairs (the signal speed) rides on this pass:
// visit.pair(a, b, dx_ab, r) gives pair (a, b)'s value for a, once for every partner b of every
// a, and visit.store(a, v) folds the largest of a's values into a's result. The maximum is kept in
// a register over a's partners, not re-read from memory after every pair.
struct NoVisit {
    template <class... T>
    double pair(const T&...) const { return 0.0; }
    void store(std::size_t, double) const {}
};

// One range's part of the pass over all pairs after the density stage: visits the partners of
// every b in [begin, end), appends the extras (a, b) it finds (a's list lacks its partner b) and
// returns the number of partner entries visited.
// flatten: the partner loop inlined, so that the running maximum stays in a register (measured:
// the pass 5-10 % faster; the pair forces' loop is faster left as a call, docs/performance.md).
template <int D, class Kernel, class Visit>
[[gnu::flatten, RSPH_VECTOR_CLONES]] std::size_t interactions_range(
    const Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& cand, std::size_t begin, std::size_t end,
    Visit& visit, std::vector<std::pair<std::uint32_t, std::uint32_t>>& extras) {
    std::size_t count = 0;
    for (std::size_t b = begin; b < end; ++b) {
        double best = -std::numeric_limits<double>::infinity();
        for_each_partner<D, Kernel>(parts, box, cand.list[b], b, [&](std::uint32_t a, const Vec<D>& dx, double r) {
            best = std::max(best, visit.pair(b, a, dx, r));
            ++count;
            // a's list holds b if b is inside what it guarantees; that covers support(h_a) (the
            // density stage sees to it), so only a partner with the larger h can be missing. The
            // support test first: it needs no more of a's data.
            const double ha = parts.h[a];
            if (ha >= parts.h[b] || r < Kernel::support(ha) || r < cand.guaranteed(a)) return;
            const auto& la = cand.list[a];
            if (!std::binary_search(la.begin(), la.end(), static_cast<std::uint32_t>(b)))
                extras.emplace_back(a, static_cast<std::uint32_t>(b));
        });
        visit.store(b, best);
    }
    return count;
}

// The end of the pass: inserts the extras into their lists (in sorted order, so the lists do not
// depend on how the pass was split) and visits them from the side that lacked them.
template <int D, class Visit>
NeighbourStats insert_extras(const Particles<D>& parts, const Box<D>& box, NeighbourCandidates& cand,
                             std::vector<std::pair<std::uint32_t, std::uint32_t>>& extras, std::size_t counted,
                             Visit& visit) {
    std::sort(extras.begin(), extras.end());
    for (const auto& [a, b] : extras) {
        auto& la = cand.list[a];
        if (la.size() == la.capacity()) la.reserve(la.size() + la.size() / 16 + 1);  // not doubled
        la.insert(std::lower_bound(la.begin(), la.end(), b), b);
        const Vec<D> dx = box.displacement(parts.x[a], parts.x[b]);
        visit.store(a, visit.pair(a, b, dx, dx.norm()));
    }
    NeighbourStats st;
    st.extras = extras.size();
    st.interactions = counted + extras.size();
    return st;
}

// What the threads of a split pass over pairs collected: extras and partner counts.
struct InteractionsFound {
    using Extras = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
    tbb::enumerable_thread_specific<Extras> extras;
    tbb::enumerable_thread_specific<std::size_t> counted{0};

    template <int D, class Visit>
    NeighbourStats insert(const Particles<D>& parts, const Box<D>& box, NeighbourCandidates& cand, Visit& visit) {
        Extras all;
        for (auto& v : extras) all.insert(all.end(), v.begin(), v.end());
        std::size_t total = 0;
        for (std::size_t c : counted) total += c;
        return insert_extras(parts, box, cand, all, total, visit);
    }
};

// The pass over all pairs after the density stage: counts interactions, finds and inserts the
// extras (a's list then holds every partner of a).
template <int D, class Kernel, class Visit = NoVisit>
NeighbourStats find_interactions(const Particles<D>& parts, const Box<D>& box, NeighbourCandidates& cand,
                                 Visit&& visit = {}) {
    InteractionsFound found;
    parallel_for_chunks(parts.size(), [&](std::size_t begin, std::size_t end) {
        found.counted.local() +=
            interactions_range<D, Kernel>(parts, box, cand, begin, end, visit, found.extras.local());
    });
    return found.insert(parts, box, cand, visit);
}

}  // namespace rsph
