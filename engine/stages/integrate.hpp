#pragma once
// Advance one step. Fluid particles: x += dt x*, v += dt a, e += dt de/dt, where x* is the
// time-centred velocity of eq. (25) (time_centred) or the old velocity (forward Euler, the paper's
// choice for SPH). Boundary particles move with their own, fixed velocity.
#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace rsph {

template <int D>
void integrate(Particles<D>& parts, const Box<D>& box, double dt) {
    parallel_for(parts.size(), [&](std::size_t i) {
        if (parts.kind[i] == ParticleKind::fluid) {
            parts.x[i] += dt * parts.vhalf[i];
            parts.v[i] += dt * parts.a[i];
            parts.e[i] += dt * parts.dedt[i];
        } else {
            parts.x[i] += dt * parts.v[i];
        }
        if (box.any_periodic()) parts.x[i] = box.wrap(parts.x[i]);
    });
}

}  // namespace rsph
