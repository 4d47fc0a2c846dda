#pragma once
// What a pair reads of its partner, packed into one 128-byte record per particle, built once a step
// after the density stage (and the ghost states) and read by the pass over pairs
// (neighbours/neighbour_lists.hpp) and by the pair forces (stages/pair_forces.hpp). Without it the
// partner loops wait on loads from about ten separate arrays per partner (docs/performance.md).
// Copies only: every result is bitwise the one computed from the arrays.
//
// The first cache line holds what the pass over pairs reads (x, h, v and the sound speed c of
// the signal speed); the second what only the pair forces add (density, pressure, kernel factors,
// the Riemann solvers' wave inputs, id).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "riemann/primitive.hpp"
#include "riemann/roe.hpp"
#include "schemes/pair_value.hpp"
#include "schemes/scheme_config.hpp"

namespace rsph {

// Whether the pair states are the particle states themselves, so that the per-particle wave inputs
// of the Riemann solver can be computed once per particle (everything but GSPH order 2).
inline bool pair_states_are_particle_states(const SchemeConfig& cfg) {
    return cfg.kind != SchemeKind::sph && !(cfg.kind == SchemeKind::gsph && cfg.gsph.order == 2);
}

// sqrt(rho), c^2, c of particle i for the Riemann solvers (see riemann::WaveInputs).
template <int D>
riemann::WaveInputs particle_wave_inputs(const Particles<D>& parts, std::size_t i, double gamma) {
    return riemann::wave_inputs(riemann::Primitive{parts.rho[i], 0.0, parts.p[i]}, gamma);
}


template <int D>
struct alignas(64) PartnerState {
    // first line: the pass over pairs
    Vec<D> x;
    double h;
    Vec<D> v;
    double c;  // the particle's sound speed (parts.c): signal speed, SPH's viscosity
    // second line: the pair forces
    double rho, p;
    double inv_h, k;              // KernelTerm (GSPH, RSPH)
    double sqrt_rho, c2, c_wave;  // riemann::WaveInputs where the pair states are the particle states
    std::uint64_t id;
};
static_assert(sizeof(PartnerState<3>) == 128 && sizeof(PartnerState<2>) == 128 && sizeof(PartnerState<1>) == 128);
static_assert(offsetof(PartnerState<3>, c) + sizeof(double) <= 64, "the pass over pairs reads one cache line");

// The records and whether they hold this step's states: the pass over pairs packs them (`current`),
// the pair forces then use them and clear the mark; a pair-force stage that finds no current
// records packs them itself (tests, benchmarks, the block graph).
template <int D>
struct PairForceWork {
    std::vector<PartnerState<D>> partners;
    bool current = false;
};

// The packed records: the particle arrays, particle_wave_inputs() and kernel_term().
template <int D, class Kernel>
void pack_partner_states(const Particles<D>& parts, const SchemeConfig& cfg, std::vector<PartnerState<D>>& out) {
    out.resize(parts.size());
    const bool sph = cfg.kind == SchemeKind::sph;
    const bool waves = pair_states_are_particle_states(cfg);
    parallel_for(parts.size(), [&](std::size_t i) {
        PartnerState<D>& q = out[i];
        q.x = parts.x[i];
        q.h = parts.h[i];
        q.v = parts.v[i];
        q.c = parts.c[i];
        q.rho = parts.rho[i];
        q.p = parts.p[i];
        const KernelTerm kt = sph ? KernelTerm{0.0, 0.0} : kernel_term<Kernel>(parts.h[i], parts.rho[i], cfg.gradient_scale);
        q.inv_h = kt.inv_h;
        q.k = kt.k;
        const riemann::WaveInputs wi = waves ? particle_wave_inputs(parts, i, cfg.gamma) : riemann::WaveInputs{0.0, 0.0, 0.0};
        q.sqrt_rho = wi.sqrt_rho;
        q.c2 = wi.c2;
        q.c_wave = wi.c;
        q.id = parts.id[i];
    });
}

// The pass over pairs reading the packed records (the same accessors as ArrayPartners,
// neighbours/neighbour_lists.hpp).
template <int D>
struct PackedPartners {
    const PartnerState<D>* ps;
    const Vec<D>& x(std::size_t j) const { return ps[j].x; }
    double h(std::size_t j) const { return ps[j].h; }
    const Vec<D>& v(std::size_t j) const { return ps[j].v; }
    double c(std::size_t j) const { return ps[j].c; }
};

}  // namespace rsph
