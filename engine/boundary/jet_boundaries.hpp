#pragma once
// Boundary conditions of the free jet, applied after every step:
// - velocity inlet: a reservoir particle that has crossed z = 0 becomes fluid, and a new one is
//   added `layers` spacings below it in the same column, so the reservoir stays full and the
//   inflow is rho_j v_j per column cross-section (the nozzle's columns cover pi r^2);
// - no-slip adiabatic wall: the wall ghosts stay put and mirror the state of the fluid next to
//   them (boundary/wall_states.hpp); a fluid particle that reaches z < 0 is reflected (position
//   and normal velocity), so none crosses the wall;
// - pressure outlets on the other faces: a buffer of ghosts that moves with the gas, holds the
//   ambient pressure and exchanges particles with the fluid (boundary/outlet_buffer.hpp).
// New ids continue from `next_id` in index order, so they are unique and stable and do not
// depend on the thread count.
#include <cstdint>

#include "boundary/outlet_buffer.hpp"
#include "core/particles.hpp"

namespace rsph {

struct JetBoundaries {
    double spacing = 1.0;
    int layers = 4;
    std::uint64_t next_id = 0;
    std::uint64_t injected = 0, removed = 0, entered = 0;  // removed: gas that left through the outlets
    std::uint64_t not_refilled = 0;  // entries whose refill ghost would have sat on another (outlet_buffer.hpp)
    OutletBuffer<3> outlets;

    void operator()(Particles<3>& p) {
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i) {
            if (p.kind[i] == ParticleKind::inlet) {
                if (p.x[i][2] < 0.0) continue;
                p.kind[i] = ParticleKind::fluid;
                // copies: append() may reallocate the arrays these would point into
                Vec<3> x = p.x[i];
                x[2] -= layers * spacing;
                const Vec<3> v = p.v[i];
                const double m = p.m[i], rho = p.rho[i], pr = p.p[i], e = p.e[i], h = p.h[i], c = p.c[i];
                const std::size_t k = p.append(x, v, m, rho, pr, e, h, next_id++, ParticleKind::inlet, 1);
                p.c[k] = c;
                ++injected;
                continue;
            }
            if (p.kind[i] != ParticleKind::fluid) continue;
            Vec<3>& x = p.x[i];
            if (x[2] < 0.0) {  // wall (or back into the nozzle): reflect
                x[2] = -x[2];
                p.v[i][2] = -p.v[i][2];
                p.vhalf[i][2] = -p.vhalf[i][2];
            }
        }
        const auto counts = outlets.exchange(p, next_id);
        removed += counts.left;
        entered += counts.entered;
        not_refilled += counts.not_refilled;
    }
};

}  // namespace rsph
