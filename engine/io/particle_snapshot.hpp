#pragma once
// SoA particles -> SnapshotData (fluid particles only, vectors padded to 3 components; a
// distributed run's halo copies, where `skip[i]` is non-zero, left out).
#include <cstdint>
#include <string>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "io/snapshot.hpp"

namespace rsph::io {

template <int D>
SnapshotData to_snapshot(const Particles<D>& p, double time, const Box<D>& box, const std::string& scheme,
                         const std::uint8_t* skip = nullptr) {
    SnapshotData s;
    s.time = time;
    s.dimension = D;
    s.scheme = scheme;
    for (int k = 0; k < D; ++k) {
        s.box_size[k] = box.hi[k] - box.lo[k];
        s.box_lower_corner[k] = box.lo[k];
        s.periodic[k] = box.periodic[k] ? 1 : 0;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid || (skip && skip[i])) continue;
        for (int k = 0; k < 3; ++k) {
            s.coordinates.push_back(k < D ? p.x[i][k] : 0.0);
            s.velocities.push_back(k < D ? p.v[i][k] : 0.0);
        }
        s.masses.push_back(p.m[i]);
        s.densities.push_back(p.rho[i]);
        s.pressures.push_back(p.p[i]);
        s.internal_energies.push_back(p.e[i]);
        s.smoothing_lengths.push_back(p.h[i]);
        s.ids.push_back(p.id[i]);
        s.origin.push_back(p.origin[i]);
    }
    return s;
}

}  // namespace rsph::io
