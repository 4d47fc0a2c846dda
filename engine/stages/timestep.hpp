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
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace rsph {

// Signal speed of the pair as seen from a (symmetric in a and b).
template <int D>
double pair_signal_speed(const Particles<D>& parts, std::size_t a, std::size_t b, const Vec<D>& dx, double r) {
    const double w = (parts.v[a] - parts.v[b]).dot(dx) / r;
    return parts.c[a] + parts.c[b] + 3.0 * std::max(0.0, -w);
}

// Collects vsig_a = max(2 c_a, max_b vsig_ab) in the pass that completes the lists (one pass over
// the pairs' geometry instead of two).
template <int D>
struct SignalSpeedVisitor {
    const Particles<D>& parts;
    std::vector<double>& vsig;
    double pair(std::size_t a, std::size_t b, const Vec<D>& dx, double r) const {
        // A receding pair adds nothing to c_a + c_b (bitwise: 3 max(0, -w) is +0), so the division
        // in w is only done for approaching ones.
        if ((parts.v[a] - parts.v[b]).dot(dx) >= 0.0) return parts.c[a] + parts.c[b];
        return pair_signal_speed(parts, a, b, dx, r);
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
