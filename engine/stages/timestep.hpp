#pragma once
// CFL time step, dt = cfl * min_a h_a / vsig_a, with Monaghan's pair signal speed
//   vsig_ab = c_a + c_b - 3 min(0, w_ab),   w_ab = v_ab . x_ab / |x_ab|
// built from relative velocities only, so dt (and hence RSPH's sample point) does not depend on
// the frame. The viscous term for approaching pairs keeps SPH stable on the strong blast of Test 6.
// Receding pairs add nothing on purpose: counting them (3|w|) shrinks dt in the near-vacuum
// expansion of Test 5, which pushes RSPH's sample point eps r/(2 dt) outside the wave fan, onto the
// outer states, and over-cools the central particles until e < 0 (measured; see README).
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/candidates.hpp"

namespace rsph {

template <int D>
double signal_speed(const Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb, std::size_t i) {
    double vsig = 2.0 * parts.c[i];
    for (const std::uint32_t j : nb.list[i]) {
        const Vec<D> dx = box.displacement(parts.x[i], parts.x[j]);
        const double r = dx.norm();
        const double w = (parts.v[i] - parts.v[j]).dot(dx) / r;
        vsig = std::max(vsig, parts.c[i] + parts.c[j] + 3.0 * std::max(0.0, -w));
    }
    return vsig;
}

template <int D>
double cfl_time_step(const Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb, double cfl) {
    return parallel_min(parts.size(), [&](std::size_t i) {
        if (parts.kind[i] != ParticleKind::fluid) return std::numeric_limits<double>::infinity();
        return cfl * parts.h[i] / signal_speed(parts, box, nb, i);
    });
}

}  // namespace rsph
