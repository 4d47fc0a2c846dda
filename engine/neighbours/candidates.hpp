#pragma once
// Neighbour candidates: for each particle a, every particle within support(h_a) * margin, found
// with the kd-tree. The margin lets the smoothing-length iteration grow h without a new query;
// a particle whose h outgrows it is re-queried on its own (see stages/density.hpp).
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/kdtree.hpp"

namespace rsph {

struct NeighbourCandidates {
    std::vector<std::vector<std::uint32_t>> list;  // KdTree::radius_query order, includes the particle itself
    std::vector<double> radius;                    // the radius each list was queried with
};

template <int D, class Kernel>
void query_candidates(const KdTree<D>& tree, const Particles<D>& parts, double margin,
                      NeighbourCandidates& cand) {
    const std::size_t n = parts.size();
    cand.list.resize(n);
    cand.radius.resize(n);
    parallel_for(n, [&](std::size_t i) {
        cand.radius[i] = Kernel::support(parts.h[i]) * margin;
        tree.radius_query(parts.x[i], cand.radius[i], cand.list[i]);
    });
}

}  // namespace rsph
