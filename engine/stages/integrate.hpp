#pragma once
// Advance one step. Fluid particles: x += dt x*, v += dt a, e += dt de/dt, where x* is the
// time-centred velocity of eq. (25) (time_centred) or the old velocity (forward Euler, the paper's
// choice for SPH). Boundary particles move with their own, fixed velocity.
// A fluid particle's h is extrapolated with its rate over the last step, h += dt dh/dt: the
// density stage's iteration then starts next to its root (stages/density.hpp).
#include <algorithm>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace rsph {

// Advance particle i; returns its displacement.
template <int D>
double integrate_one(Particles<D>& parts, const Box<D>& box, double dt, std::size_t i) {
    const Vec<D> dx = dt * (parts.kind[i] == ParticleKind::fluid ? parts.vhalf[i] : parts.v[i]);
    parts.x[i] += dx;
    if (parts.kind[i] == ParticleKind::fluid) {
        parts.v[i] += dt * parts.a[i];
        parts.e[i] += dt * parts.dedt[i];
        parts.h[i] += dt * parts.dhdt[i];
    }
    if (box.any_periodic()) parts.x[i] = box.wrap(parts.x[i]);
    return dx.norm();
}

// Advance [begin, end); returns the largest displacement there.
template <int D>
double integrate_range(Particles<D>& parts, const Box<D>& box, double dt, std::size_t begin, std::size_t end) {
    double m = 0.0;
    for (std::size_t i = begin; i < end; ++i) m = std::max(m, integrate_one(parts, box, dt, i));
    return m;
}

// Returns the largest displacement of any particle (for the neighbour lists' skin).
template <int D>
double integrate(Particles<D>& parts, const Box<D>& box, double dt) {
    return parallel_max(parts.size(), [&](std::size_t i) { return integrate_one(parts, box, dt, i); });
}

}  // namespace rsph
