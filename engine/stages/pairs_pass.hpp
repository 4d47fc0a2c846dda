#pragma once
// The pairs stage on the packed partner records (stages/partner_state.hpp): every particle's
// signal speed (stages/timestep.hpp) and the extras of its lists (neighbours/neighbour_lists.hpp),
// the work of find_interactions() with SignalSpeedVisitor, in loops without a branch on the
// partner test. That test is a coin toss for about a third of the candidates, and in the one-loop
// pass each miss stalled the loads of the next partner (perf: the pass was 17 % of a free-jet step,
// most of it after the test's branch and on the partner's loads; docs/performance.md).
//
// Per particle: (1) copy each candidate's squared distance, v_ab . x_ab, h and c into columns (the
// loads of all candidates overlap); (2) on the columns, the partner test and vsig_ab for every
// candidate, masked, in a loop the compiler vectorises; (3) the maximum, the count, and the few
// partners that may be extras, checked one by one. The arithmetic per pair is the one-loop pass's
// (the same Eigen expressions for r^2 and v_ab . x_ab, then the same operations in the same order),
// and maxima and integer counts do not depend on the order, so the signal speeds, the extras and
// the counts are bitwise those of find_interactions() (tested).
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
#include "neighbours/neighbour_lists.hpp"
#include "stages/partner_state.hpp"
#include "stages/timestep.hpp"

namespace rsph {

// One thread's columns, sized to the longest list it met.
struct PairsPassScratch {
    std::vector<double> r2, vx, h, c, valid, vsig;
    std::vector<std::int64_t> flag;  // bit 0: partner; bit 1: partner that may be an extra
    std::vector<std::uint32_t> kept;  // a skipped particle's candidates that are not skipped
    void resize(std::size_t n) {
        if (r2.size() >= n) return;
        for (auto* v : {&r2, &vx, &h, &c, &valid, &vsig}) v->resize(n);
        flag.resize(n);
    }
};

namespace detail {

// Step (2) on n columns: vsig[q] = vsig_ab for partners, -inf otherwise, and the flags.
template <class Kernel>
[[RSPH_VECTOR_CLONES]] void pair_signal_columns(std::size_t n, double hb, double cb, PairsPassScratch& w) {
    const double* __restrict r2 = w.r2.data();
    const double* __restrict vx = w.vx.data();
    const double* __restrict h = w.h.data();
    const double* __restrict c = w.c.data();
    const double* __restrict valid = w.valid.data();
    double* __restrict vsig = w.vsig.data();
    std::int64_t* __restrict flag = w.flag.data();
    constexpr double none = -std::numeric_limits<double>::infinity();
    // Every operation is done for every column and the results selected (no branch, so the loop
    // vectorises); a discarded lane may hold inf or NaN (0/0 for b itself), which no result reads.
    for (std::size_t q = 0; q < n; ++q) {
        const bool partner = (valid[q] != 0.0) & within_support<Kernel>(r2[q], hb, h[q]);
        const double r = std::sqrt(r2[q]);
        vsig[q] = partner ? pair_signal_speed(cb, c[q], vx[q], r) : none;
        // interactions_range(): only a partner with the larger h can be missing from the other's list
        const bool maybe_extra = partner & (h[q] < hb) & (r >= Kernel::support(h[q]));
        flag[q] = static_cast<std::int64_t>(partner) | (static_cast<std::int64_t>(maybe_extra) << 1);
    }
}

}  // namespace detail

// The pass for particles [begin, end): writes vsig[b] = max(vsig[b], max_a vsig_ab), appends the
// extras (a, b) found and returns the number of partner entries visited (interactions_range()).
// A particle with skip[b] set (a distributed run's halo copy: its signal speed bounds no time
// step below its owner's, and its pairs with other copies are nobody's) visits only its
// candidates without: the extras of those it may be missing from, and a signal speed over them.
// Its partners are not counted.
template <int D, class Kernel>
std::size_t signal_speeds_and_extras_range(const Particles<D>& parts, const PartnerState<D>* ps, const Box<D>& box,
                                           const NeighbourCandidates& cand, std::size_t begin, std::size_t end,
                                           std::vector<double>& vsig,
                                           std::vector<std::pair<std::uint32_t, std::uint32_t>>& extras,
                                           PairsPassScratch& w, const std::uint8_t* skip = nullptr) {
    std::size_t count = 0;
    for (std::size_t b = begin; b < end; ++b) {
        const std::uint32_t* l = cand.list[b].data();
        std::size_t n = cand.list[b].size();
        const bool skipped = skip && skip[b];
        if (skipped) {
            w.kept.clear();
            for (std::size_t q = 0; q < n; ++q)
                if (!skip[l[q]]) w.kept.push_back(l[q]);
            l = w.kept.data();
            n = w.kept.size();
        }
        w.resize(n);
        const PartnerState<D>& qb = ps[b];
        // (1) the columns; a candidate that is b itself, or a prescribed particle next to a
        // prescribed b, is no partner (for_each_partner())
        for (std::size_t q = 0; q < n; ++q) {
            const std::uint32_t j = l[q];
            const PartnerState<D>& qj = ps[j];
            const Vec<D> dx = box.displacement(qb.x, qj.x);
            w.r2[q] = dx.squaredNorm();
            w.vx[q] = (qb.v - qj.v).dot(dx);
            w.h[q] = qj.h;
            w.c[q] = qj.c;
            w.valid[q] = (j != b && may_interact(parts.kind[b], parts.kind[j])) ? 1.0 : 0.0;
        }
        // (2)
        detail::pair_signal_columns<Kernel>(n, qb.h, qb.c, w);
        // (3) four running maxima (max is exact and order-free), the count, the possible extras
        double m0 = -std::numeric_limits<double>::infinity(), m1 = m0, m2 = m0, m3 = m0;
        std::size_t q = 0;
        for (; q + 4 <= n; q += 4) {
            m0 = std::max(m0, w.vsig[q]);
            m1 = std::max(m1, w.vsig[q + 1]);
            m2 = std::max(m2, w.vsig[q + 2]);
            m3 = std::max(m3, w.vsig[q + 3]);
        }
        for (; q < n; ++q) m0 = std::max(m0, w.vsig[q]);
        vsig[b] = std::max(vsig[b], std::max(std::max(m0, m1), std::max(m2, m3)));
        std::int64_t any_extra = 0;
        for (q = 0; q < n; ++q) {
            count += static_cast<std::size_t>(w.flag[q] & 1) * !skipped;
            any_extra |= w.flag[q];
        }
        if (!(any_extra & 2)) continue;
        for (q = 0; q < n; ++q) {
            if (!(w.flag[q] & 2)) continue;
            const std::uint32_t a = l[q];
            if (std::sqrt(w.r2[q]) < cand.guaranteed(a)) continue;
            const auto& la = cand.list[a];
            if (!std::binary_search(la.begin(), la.end(), static_cast<std::uint32_t>(b)))
                extras.emplace_back(a, static_cast<std::uint32_t>(b));
        }
    }
    return count;
}

// The pairs stage: resets and collects the signal speeds, finds and inserts the extras
// (find_interactions() with SignalSpeedVisitor on the records, bitwise).
template <int D, class Kernel>
NeighbourStats signal_speeds_and_extras(const Particles<D>& parts, const PartnerState<D>* ps, const Box<D>& box,
                                        NeighbourCandidates& cand, std::vector<double>& vsig,
                                        const std::uint8_t* skip = nullptr) {
    reset_signal_speeds(parts, vsig);
    InteractionsFound found;
    tbb::enumerable_thread_specific<PairsPassScratch> scratch;
    parallel_for_chunks(parts.size(), [&](std::size_t begin, std::size_t end) {
        found.counted.local() += signal_speeds_and_extras_range<D, Kernel>(parts, ps, box, cand, begin, end, vsig,
                                                                           found.extras.local(), scratch.local(), skip);
    });
    // the extras are visited from the side that lacked them, as in find_interactions()
    const PackedPartners<D> src{ps};
    SignalSpeedVisitor<D, PackedPartners<D>> visit{src, vsig};
    return found.insert(parts, box, cand, visit);
}

}  // namespace rsph
