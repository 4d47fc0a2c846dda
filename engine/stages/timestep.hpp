#pragma once
// CFL time step, dt = cfl * min_a h_a / vsig_a, with Monaghan's pair signal speed
//   vsig_ab = c_a + c_b - 3 min(0, w_ab),   w_ab = v_ab . x_ab / |x_ab|
// built from relative velocities only, so dt (and hence RSPH's sample point) does not depend on
// the frame. The viscous term for approaching pairs keeps SPH stable on the strong blast of Test 6.
// Receding pairs add nothing on purpose: counting them (3|w|) shrinks dt in the near-vacuum
// expansion of Test 5, which pushes RSPH's sample point eps r/(2 dt) outside the wave fan, onto the
// outer states, and over-cools the central particles until e < 0 (measured: docs/design.md, "Sample range").
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/neighbour_lists.hpp"

namespace rsph {

// vsig_ab of a pair (symmetric in a and b) from c_a, c_b, vx = v_ab . x_ab and r = |x_ab|. A
// receding pair gives c_a + c_b (adding +0 leaves it bitwise); a select, so loops vectorise.
inline double pair_signal_speed(double ca, double cb, double vx, double r) {
    const double approaching = 3.0 * std::max(0.0, -(vx / r));
    return (ca + cb) + (vx >= 0.0 ? 0.0 : approaching);
}

// Collects vsig_a = max(2 c_a, max_b vsig_ab) in the pass that completes the lists (one pass over
// the pairs' geometry instead of two). Velocities and sound speeds come from `src`: the particle
// arrays (ArrayPartners) or the packed records that copy them (stages/partner_state.hpp).
template <int D, class Source = ArrayPartners<D>>
struct SignalSpeedVisitor {
    Source src;
    std::vector<double>& vsig;
    double pair(std::size_t a, std::size_t b, const Vec<D>& dx, double r) const {
        return pair_signal_speed(src.c(a), src.c(b), (src.v(a) - src.v(b)).dot(dx), r);
    }
    void store(std::size_t a, double v) const { vsig[a] = std::max(vsig[a], v); }
};

template <int D>
void reset_signal_speeds(const Particles<D>& parts, std::vector<double>& vsig) {
    vsig.resize(parts.size());
    parallel_for(parts.size(), [&](std::size_t i) { vsig[i] = 2.0 * parts.c[i]; });
}

template <int D>
double cfl_time_step(const Particles<D>& parts, const std::vector<double>& vsig, double cfl) {
    return parallel_min(parts.size(), [&](std::size_t i) {
        if (parts.kind[i] != ParticleKind::fluid) return std::numeric_limits<double>::infinity();
        return cfl * parts.h[i] / vsig[i];
    });
}

}  // namespace rsph
