#pragma once
// A velocity inlet: a reservoir of ParticleKind::inlet particles below the inlet plane
// x[axis] = position, moving into the domain with the inflow velocity and state (their vhalf, the
// motion, is that velocity). After every step a reservoir particle that has crossed the plane
// becomes fluid, and a new one is appended `layers` spacings below it in the same column, so the
// reservoir stays full and the inflow is rho v per column cross-section. New IDs continue from
// next_id in index order, so they are unique and stable and do not depend on the thread count.
#include <cstdint>

#include "core/particles.hpp"

namespace rsph {

template <int D>
struct VelocityInlet {
    int axis = D - 1;
    double position = 0.0;
    double spacing = 1.0;
    int layers = 4;
    std::uint64_t injected = 0;

    // Inlet particle i, if it crossed the plane: made fluid, its column refilled (origin 1: gas
    // from the inlet). Returns whether it did.
    bool admit(Particles<D>& p, std::size_t i, std::uint64_t& next_id) {
        if (p.kind[i] != ParticleKind::inlet || p.x[i][axis] < position) return false;
        p.kind[i] = ParticleKind::fluid;
        // copies: append() may reallocate the arrays these would point into
        Vec<D> x = p.x[i];
        x[axis] -= layers * spacing;
        const Vec<D> v = p.v[i];
        const double m = p.m[i], rho = p.rho[i], pr = p.p[i], e = p.e[i], h = p.h[i], c = p.c[i];
        const std::size_t k = p.append(x, v, m, rho, pr, e, h, next_id++, ParticleKind::inlet, 1);
        p.c[k] = c;
        ++injected;
        return true;
    }
};

}  // namespace rsph
