#pragma once
// Neighbour candidates: for each particle a, every particle within support(h_a) * margin, found
// with the kd-tree. The margin lets the smoothing-length iteration grow h without a new query,
// and lets the lists serve several steps while the particles move (a Verlet skin): a list queried
// with radius R stays complete within R - 2 (drift since its query), where `drift` sums the
// largest displacement of any particle over the steps. A particle whose h outgrows what its list
// guarantees is re-queried on its own (stages/density.hpp), from the tree of the last rebuild
// (see requery); the step context rebuilds everything
// when particles were added, removed or reordered, or when too many needed a re-query.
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
#include <vector>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/kdtree.hpp"

namespace rsph {

struct NeighbourCandidates {
    std::vector<std::vector<std::uint32_t>> list;  // ascending indices, includes the particle itself
    std::vector<double> radius;                    // the radius each list was queried with
    std::vector<double> drift_at_query;            // `drift` when each list was queried
    double drift = 0.0;           // sum over steps of the largest displacement of any particle
    double drift_at_build = 0.0;  // `drift` when the tree was built
    double min_skin = 0.0;        // smallest radius - support(h) at the last full query
    std::uint64_t generation = ~std::uint64_t{0};  // Particles::generation the lists index into

    bool valid_for(std::uint64_t particle_generation) const { return generation == particle_generation; }
    // Every b with |x_a - x_b| < guaranteed(a) is in list[a].
    double guaranteed(std::size_t a) const { return radius[a] - 2.0 * (drift - drift_at_query[a]); }
    // Whether one more step moving particles by `max_displacement` would use up the skin of the
    // last full query everywhere (every list would then need a re-query).
    bool skin_spent_after(double max_displacement) const {
        return 2.0 * (drift + max_displacement - drift_at_build) > min_skin;
    }
    // A step moved no particle further than `max_displacement`.
    void moved(double max_displacement) { drift += max_displacement; }
};

inline constexpr std::size_t candidate_group_size = 8;

// All j with |x_j - x_i| < radius (minimum image), ascending: the candidates of one particle alone.
template <int D>
void query_one(const KdTree<D>& tree, const Vec<D>& x, double radius, std::vector<std::uint32_t>& out) {
    tree.radius_query(x, radius, out);
    std::sort(out.begin(), out.end());
}

template <int D, class Kernel>
void query_candidates(const KdTree<D>& tree, const Particles<D>& parts, double margin,
                      NeighbourCandidates& cand) {
    const std::size_t n = parts.size();
    const Box<D>& box = tree.box();
    cand.list.resize(n);
    cand.radius.resize(n);
    cand.drift_at_query.assign(n, cand.drift);
    cand.drift_at_build = cand.drift;
    cand.generation = parts.generation;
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
    });
    cand.min_skin = parallel_min(n, [&](std::size_t i) { return cand.radius[i] - Kernel::support(parts.h[i]); });
}

// Re-query particle a alone with radius `radius` at the current positions. The tree holds the
// positions of its build; every particle has moved by at most the drift since, so the tree is
// asked for a ball that much wider and the answer filtered at the current positions.
template <int D>
void requery(const KdTree<D>& tree, const std::vector<Vec<D>>& x, std::size_t a, double radius,
             NeighbourCandidates& cand) {
    const Box<D>& box = tree.box();
    std::vector<std::uint32_t> near;
    query_one(tree, x[a], radius + (cand.drift - cand.drift_at_build), near);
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
    cand.drift_at_query[a] = cand.drift;
}

}  // namespace rsph
