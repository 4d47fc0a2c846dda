#pragma once
#include <cstdint>
// Advance one step. Every particle moves with its vhalf: x += dt vhalf. A fluid particle's vhalf is
// x* of the pair-force stage, the time-centred velocity of eq. (25) (time_centred) or the old
// velocity (forward Euler, the paper's choice for SPH), and it evolves: v += dt a,
// e += dt de/dt. A ghost's vhalf is its motion, which the boundary layer that owns it sets (its
// velocity may be a mirrored state rather than a motion: boundary/wall_states.hpp); its state is
// that layer's too.
// A fluid particle's h is extrapolated with its rate over the last step, h += dt dh/dt: the
// density stage's iteration then starts next to its root (stages/density.hpp).
#include <algorithm>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"

namespace rsph {

// Advance particle i, adding its displacement to path[i] (the neighbour lists' record of how far
// each particle moved, neighbours/candidates.hpp) unless path is null.
template <int D>
void integrate_one(Particles<D>& parts, const Box<D>& box, double dt, std::size_t i, double* path) {
    const Vec<D> dx = dt * parts.vhalf[i];
    parts.x[i] += dx;
    if (parts.kind[i] == ParticleKind::fluid) {
        parts.v[i] += dt * parts.a[i];
        parts.e[i] += dt * parts.dedt[i];
        parts.h[i] += dt * parts.dhdt[i];
    }
    if (box.any_periodic()) parts.x[i] = box.wrap(parts.x[i]);
    if (path) path[i] += dx.norm();
}

template <int D>
void integrate_range(Particles<D>& parts, const Box<D>& box, double dt, std::size_t begin, std::size_t end,
                     double* path = nullptr) {
    for (std::size_t i = begin; i < end; ++i) integrate_one(parts, box, dt, i, path);
}

// skip (optional): particles left where they are (a distributed run's halo copies, which take
// their owners' state at the next step instead).
template <int D>
void integrate(Particles<D>& parts, const Box<D>& box, double dt, double* path = nullptr, const std::uint8_t* skip = nullptr) {
    parallel_for_chunks(parts.size(), [&](std::size_t begin, std::size_t end) {
        if (!skip) return integrate_range(parts, box, dt, begin, end, path);
        for (std::size_t i = begin; i < end; ++i)
            if (!skip[i]) integrate_one(parts, box, dt, i, path);
    });
}

}  // namespace rsph
