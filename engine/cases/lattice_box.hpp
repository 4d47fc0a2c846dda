#pragma once
// Generated test boxes for benchmarks and scaling runs: a periodic cube of n^d particles on a
// unit-spacing lattice, positions jittered by `jitter` spacings and velocities by `vjitter`,
// at uniform density or with a Sod-like density jump (rho 1 | 0.25 at mid-x, p 1 | 0.1795).
#include <cstdint>
#include <random>

#include "graph/step_context.hpp"

namespace rsph {

struct LatticeBox {
    int n = 22;              // particles per side
    double jitter = 0.1;     // position perturbation, in lattice spacings
    double vjitter = 0.1;    // velocity perturbation
    bool density_jump = false;
    std::uint64_t seed = 42;
};

template <int D, class Context = StepContext<D>>
void make_lattice_box(const LatticeBox& b, Context& ctx) {
    ctx.box.lo.setZero();
    ctx.box.hi = Vec<D>::Constant(b.n);
    ctx.box.periodic.fill(true);
    std::mt19937_64 rng(b.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const IdealGas eos = ctx.eos();
    std::uint64_t id = 0;
    std::int64_t total = 1;
    for (int k = 0; k < D; ++k) total *= b.n;
    for (std::int64_t c = 0; c < total; ++c) {
        Vec<D> x, v;
        std::int64_t rem = c;
        for (int k = 0; k < D; ++k) {
            x[k] = static_cast<double>(rem % b.n) + 0.5 + b.jitter * u(rng);
            rem /= b.n;
            v[k] = b.vjitter * u(rng);
        }
        const bool left = !b.density_jump || x[0] < 0.5 * b.n;
        const double rho = left ? 1.0 : 0.25, p = left ? 1.0 : 0.1795;
        // equal spacing, so the jump is carried by the mass
        ctx.parts.append(ctx.box.wrap(x), v, rho, rho, p, eos.internal_energy(rho, p), ctx.density.h_factor, id++,
                         ParticleKind::fluid);
    }
}

}  // namespace rsph
