#pragma once
// Neighbour candidates: for each particle a, every particle within support(h_a) * margin, found
// with the kd-tree. The margin lets the smoothing-length iteration grow h without a new query,
// and lets the lists serve several steps while the particles move (a Verlet skin).
//
// Kept lists and fast particles. Each particle's path length since the tree was built is summed
// (`moved`, written by the integration). Particles that moved less than `slow_limit` (half the
// skin) are slow; the others are fast. For a slow pair, |x_a - x_b| has shrunk since a's list was
// queried by at most a's own path plus the most any slow particle moved (both since the build,
// an upper bound that needs no per-list record), so a's list holds every slow b within
//     radius_a - moved_a - slow_moved.
// Fast particles are re-queried at the start of every step (refresh_fast), all with one radius
// that covers every particle's margin * support, and each is inserted into the lists of the slow
// particles it finds that lack it: a slow list then also holds every fast particle within that
// radius, so guaranteed(a) is the smaller of the two bounds. A list queried in the current step
// (rebuild, fast re-query, or the density stage's re-query when h outgrows the guarantee,
// stages/density.hpp) is exact. Only the particles that move need work each step, so a flow
// where few particles move fast (the free jet) keeps its lists for many steps; the step context
// rebuilds everything when particles were removed or reordered, when too many are fast or
// needed a re-query, or when the fastest moved so far that the re-queries get wide.
//
// Appended particles. Appending keeps every index, so the lists stay valid for the particles they
// know and are extended in place (`extend`): the particles appended since the build are in the
// tree's second part at their present positions (kdtree.hpp) and count as fast until the next
// build, so each step re-queries them and inserts them into the slow lists near them. An inlet or
// outlet that adds a few particles per step then costs a few re-queries, not a rebuild.
//
// Every loop over the lists skips the entries that do not interact (neighbour_lists.hpp), and the
// lists are ascending, so the sums over partners, and the results of a run, are the same however
// long a list has been kept (tested: bitwise equal to a rebuild every step).
//
// The tree is queried once per group of consecutive particles (spatially sorted, so a group is a
// compact clump) with a ball that covers every member's ball; each member then keeps the group's
// candidates inside its own radius. One traversal serves a whole group, and the lists come out in
// ascending index order, which the pair-force stage relies on (stages/pair_forces.hpp) and which
// makes the loops over them stream through memory. A group that is not compact (particles not
// sorted, or moved across a periodic face since the last sort) is queried particle by particle.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/vector_clones.hpp"
#include "neighbours/kdtree.hpp"

namespace rsph {

struct NeighbourCandidates {
    std::vector<std::vector<std::uint32_t>> list;  // ascending indices, includes the particle itself
    std::vector<double> radius;                    // the radius each list was queried with
    std::vector<double> moved;                     // path length since the tree was built
    std::vector<std::uint32_t> round_of_query;     // the step (`round`) each list was queried in
    std::uint32_t round = 0;                       // neighbour stages so far (wraps harmlessly: a rebuild resets every list's)
    double min_skin = 0.0;    // smallest radius - support(h) at the last full query
    double slow_limit = 0.0;  // particles that moved more than this since the build are fast
    double slow_moved = 0.0;  // the most any slow particle moved since the build
    double max_moved = 0.0;   // the most any particle moved since the build (widens tree queries)
    double fast_radius = std::numeric_limits<double>::infinity();  // of the fast lists this step (inf: none)
    std::size_t fast = 0;     // fast particles this step
    std::size_t fast_inserted = 0;  // entries of fast particles inserted into slow lists this step
    std::uint64_t generation = ~std::uint64_t{0};  // Particles::generation the lists index into
    std::size_t built = 0;    // particles at the last full query; those appended since are fast

    bool valid_for(std::uint64_t particle_generation) const { return generation == particle_generation; }
    bool is_fast(std::size_t a) const { return a >= built || moved[a] > slow_limit; }
    // Room for the particles appended since the last query (their lists are filled by refresh_fast).
    void extend(std::size_t n) {
        list.resize(n);
        radius.resize(n, 0.0);
        moved.resize(n, 0.0);
        round_of_query.resize(n, round - 1);  // not queried in this round: guarantees nothing until it is
    }
    // Every b with |x_a - x_b| < guaranteed(a) is in list[a].
    double guaranteed(std::size_t a) const {
        if (round_of_query[a] == round) return radius[a];
        return std::min(radius[a] - moved[a] - slow_moved, fast_radius);
    }
    double* path_lengths() { return moved.data(); }
};

inline constexpr std::size_t candidate_group_size = 8;

// All j with |x_j - x_i| < radius (minimum image), ascending: the candidates of one particle alone.
template <int D>
void query_one(const KdTree<D>& tree, const Vec<D>& x, double radius, std::vector<std::uint32_t>& out) {
    tree.radius_query(x, radius, out);
    std::sort(out.begin(), out.end());
}

// Members [i0, i1) of a compact group keep the group's candidates `near` (offsets `off` from
// `centre`, one array per axis: off[k][q]) that lie within their own radius.
template <int D>
[[RSPH_VECTOR_CLONES]] void keep_within_radius(const Particles<D>& parts, const Box<D>& box, const Vec<D>& centre,
                                               std::size_t i0, std::size_t i1, const std::vector<std::uint32_t>& near,
                                               const std::vector<double>* off,
                                               std::vector<std::uint8_t>& keep, NeighbourCandidates& cand) {
    const std::size_t m = near.size();
    keep.resize(m);
    for (std::size_t i = i0; i < i1; ++i) {
        const Vec<D> xi = box.displacement(parts.x[i], centre);
        const double r2 = cand.radius[i] * cand.radius[i];
        for (std::size_t q = 0; q < m; ++q) {
            double d2 = 0.0;
            for (int k = 0; k < D; ++k) {
                const double dk = off[k][q] - xi[k];
                d2 += dk * dk;
            }
            keep[q] = d2 < r2;
        }
        std::size_t count = 0;
        for (std::size_t q = 0; q < m; ++q) count += keep[q];
        auto& l = cand.list[i];
        l.clear();
        l.reserve(count);  // exactly, where it grows: lists are most of the memory
        for (std::size_t q = 0; q < m; ++q)
            if (keep[q]) l.push_back(near[q]);
    }
}

template <int D, class Kernel>
void query_candidates(const KdTree<D>& tree, const Particles<D>& parts, double margin,
                      NeighbourCandidates& cand) {
    const std::size_t n = parts.size();
    const Box<D>& box = tree.box();
    cand.list.resize(n);
    cand.radius.resize(n);
    cand.moved.assign(n, 0.0);
    cand.round_of_query.assign(n, ++cand.round);
    cand.slow_moved = cand.max_moved = 0.0;
    cand.fast_radius = std::numeric_limits<double>::infinity();
    cand.fast = cand.fast_inserted = 0;
    cand.generation = parts.generation;
    cand.built = n;
    const std::size_t groups = (n + candidate_group_size - 1) / candidate_group_size;
    parallel_for_chunks(groups, [&](std::size_t g0, std::size_t g1) {
        std::vector<std::uint32_t> near;
        std::array<std::vector<double>, D> off;
        std::vector<std::uint8_t> keep;
        for (std::size_t g = g0; g < g1; ++g) {
            const std::size_t i0 = g * candidate_group_size, i1 = std::min(n, i0 + candidate_group_size);
            double rmax = 0.0;
            Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();  // bounding box relative to x[i0]
            for (std::size_t i = i0; i < i1; ++i) {
                cand.radius[i] = Kernel::support(parts.h[i]) * margin;
                rmax = std::max(rmax, cand.radius[i]);
                const Vec<D> d = box.displacement(parts.x[i], parts.x[i0]);
                lo = lo.cwiseMin(d);
                hi = hi.cwiseMax(d);
            }
            const Vec<D> centre = box.wrap(parts.x[i0] + 0.5 * (lo + hi));
            double extent = 0.0, reach = 0.0;
            for (std::size_t i = i0; i < i1; ++i) {
                const double e = box.displacement(parts.x[i], centre).norm();
                extent = std::max(extent, e);
                reach = std::max(reach, e + cand.radius[i]);
            }
            // Offsets from the centre are minimum images only while the group's ball is shorter than
            // half the box on periodic axes.
            bool compact = extent <= rmax;
            for (int k = 0; k < D; ++k)
                if (box.periodic[k] && !(reach < 0.5 * (box.hi[k] - box.lo[k]))) compact = false;
            if (!compact) {
                for (std::size_t i = i0; i < i1; ++i) query_one(tree, parts.x[i], cand.radius[i], cand.list[i]);
                continue;
            }
            // |x_j - c| <= |x_i - c| + |x_j - x_i| < reach; the pad covers the rounding of the norms.
            query_one(tree, centre, reach * (1.0 + 1e-12), near);
            // Offsets from the centre, one array per axis, so that the members' distance tests
            // below are plain vectorisable loops (differences of offsets: exact to round-off,
            // while the ball's radius carries the margin).
            const std::size_t m = near.size();
            for (int k = 0; k < D; ++k) off[k].resize(m);
            for (std::size_t q = 0; q < m; ++q) {
                const Vec<D> d = box.displacement(parts.x[near[q]], centre);
                for (int k = 0; k < D; ++k) off[k][q] = d[k];
            }
            keep_within_radius(parts, box, centre, i0, i1, near, off.data(), keep, cand);
        }
    });
    cand.min_skin = parallel_min(n, [&](std::size_t i) { return cand.radius[i] - Kernel::support(parts.h[i]); });
    cand.slow_limit = 0.5 * cand.min_skin;
}

// Re-query particle a alone with radius `radius` at the current positions. The tree holds the
// positions of its build; no particle has moved further than max_moved since, so the tree is
// asked for a ball that much wider and the answer filtered at the current positions.
template <int D>
void requery(const KdTree<D>& tree, const std::vector<Vec<D>>& x, std::size_t a, double radius,
             NeighbourCandidates& cand) {
    const Box<D>& box = tree.box();
    std::vector<std::uint32_t> near;
    query_one(tree, x[a], radius + cand.max_moved, near);
    const double r2 = radius * radius;
    std::size_t count = 0;
    for (const std::uint32_t j : near) count += box.displacement(x[a], x[j]).squaredNorm() < r2;
    auto& l = cand.list[a];
    l.clear();
    l.shrink_to_fit();
    l.reserve(count);  // exactly: lists are most of the memory
    for (const std::uint32_t j : near)
        if (box.displacement(x[a], x[j]).squaredNorm() < r2) l.push_back(j);
    cand.radius[a] = radius;
    cand.round_of_query[a] = cand.round;
}

// How far the particles moved since the build, for the decision to rebuild or to refresh.
struct MotionSinceBuild {
    std::size_t fast = 0;    // particles that moved more than slow_limit, and those appended since
    double max_moved = 0.0;  // over the tree's built part (its appended part is at present positions)
};

inline MotionSinceBuild motion_since_build(const NeighbourCandidates& cand) {
    const std::size_t n = std::min(cand.built, cand.moved.size());
    return {parallel_count(n, [&](std::size_t i) { return cand.moved[i] > cand.slow_limit ? 1 : 0; }) +
                (cand.moved.size() - n),
            parallel_max(n, [&](std::size_t i) { return cand.moved[i]; })};
}

// The start of a step on kept lists: re-query every fast particle at the current positions with
// one radius covering every particle's margin * support, and insert it into the lists of the
// slow particles it finds that lack it (in sorted order, so the lists do not depend on the
// thread count). See the top of the file for what the lists then guarantee. The tree's appended
// part must be current (KdTree::extend) and the lists extended to every particle.
template <int D, class Kernel>
void refresh_fast(const KdTree<D>& tree, const Particles<D>& parts, double margin, const MotionSinceBuild& motion,
                  NeighbourCandidates& cand) {
    const std::size_t n = parts.size();
    ++cand.round;
    cand.max_moved = motion.max_moved;
    cand.slow_moved = parallel_max(n, [&](std::size_t i) { return cand.is_fast(i) ? 0.0 : cand.moved[i]; });
    std::vector<std::uint32_t> fast;
    fast.reserve(motion.fast);
    for (std::size_t i = 0; i < n; ++i)
        if (cand.is_fast(i)) fast.push_back(static_cast<std::uint32_t>(i));
    cand.fast = fast.size();
    cand.fast_inserted = 0;
    if (fast.empty()) {
        cand.fast_radius = std::numeric_limits<double>::infinity();
        return;
    }
    cand.fast_radius = margin * Kernel::support(parallel_max(n, [&](std::size_t i) { return parts.h[i]; }));
    using Missing = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
    tbb::enumerable_thread_specific<Missing> missing;
    parallel_for_chunks(fast.size(), [&](std::size_t k0, std::size_t k1) {
        for (std::size_t k = k0; k < k1; ++k) requery(tree, parts.x, fast[k], cand.fast_radius, cand);
    });
    parallel_for_chunks(fast.size(), [&](std::size_t k0, std::size_t k1) {
        Missing& out = missing.local();
        for (std::size_t k = k0; k < k1; ++k) {
            const std::uint32_t b = fast[k];
            for (const std::uint32_t a : cand.list[b]) {
                if (a == b || cand.is_fast(a)) continue;
                const auto& la = cand.list[a];
                if (!std::binary_search(la.begin(), la.end(), b)) out.emplace_back(a, b);
            }
        }
    });
    Missing all;
    for (auto& m : missing) all.insert(all.end(), m.begin(), m.end());
    std::sort(all.begin(), all.end());
    for (const auto& [a, b] : all) {
        auto& la = cand.list[a];
        if (la.size() == la.capacity()) la.reserve(la.size() + la.size() / 16 + 1);  // not doubled
        la.insert(std::lower_bound(la.begin(), la.end(), b), b);
    }
    cand.fast_inserted = all.size();
}

}  // namespace rsph
