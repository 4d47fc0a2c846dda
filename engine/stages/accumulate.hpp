#pragma once
// Gather the pair fluxes into per-particle rates, each particle summing its own pairs in the
// fixed CSR order (no atomics; the same sums for any thread count).
//   acceleration: eq. (10) / eq. (23)
//   time-centred velocity: eq. (25), x*_a = v_a + dt/2 a_a
//   energy rate: eq. (11) (SPH) / eq. (24) (GSPH, RSPH)
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/pair_list.hpp"
#include "schemes/scheme_config.hpp"
#include "schemes/sph.hpp"
#include "stages/pair_flux.hpp"

namespace rsph {

template <int D>
void accumulate_rates(Particles<D>& parts, const PairList& pairs, const PairFluxes<D>& flux,
                      const SchemeConfig& cfg, double dt) {
    // The velocity that moves the particle: x* = v + f dt a with f = 0 (forward Euler),
    // 1 (symplectic Euler: the new velocity) or 1/2 (time-centred, eq. 25).
    const double f = cfg.integrator == Integrator::time_centred ? 0.5
                     : cfg.integrator == Integrator::symplectic_euler ? 1.0 : 0.0;
    const bool sph = cfg.kind == SchemeKind::sph;
    parallel_for(parts.size(), [&](std::size_t i) {
        if (parts.kind[i] != ParticleKind::fluid) {
            parts.a[i].setZero();
            parts.dedt[i] = 0.0;
            parts.vhalf[i] = parts.v[i];
            return;
        }
        const std::uint32_t first = pairs.offset[i], last = pairs.offset[i + 1];
        auto partner = [&](std::uint32_t pk, double& sign) {
            const bool right = pairs.right[pk] == i;
            sign = right ? 1.0 : -1.0;
            return right ? pairs.left[pk] : pairs.right[pk];
        };
        auto side = [&](std::uint32_t q) { return SphSide{parts.rho[q], parts.p[q], parts.c[q], parts.h[q]}; };
        Vec<D> acc = Vec<D>::Zero();
        for (std::uint32_t k = first; k < last; ++k) {
            const std::uint32_t pk = pairs.pair_of[k];
            double s;
            const std::uint32_t j = partner(pk, s);
            acc -= (parts.m[j] * flux.coef[pk] * s) * flux.axis[pk];
        }
        const Vec<D> vstar = parts.v[i] + (f * dt) * acc;
        double de = 0.0;
        for (std::uint32_t k = first; k < last; ++k) {
            const std::uint32_t pk = pairs.pair_of[k];
            double s;
            const std::uint32_t j = partner(pk, s);
            if (sph)
                de += parts.m[j] * s * (parts.v[i] - parts.v[j]).dot(flux.axis[pk]) *
                      sph_energy_factor(side(i), side(j), flux.viscosity[pk], flux.dw[pk], cfg.sph.energy_form);
            else
                de -= parts.m[j] * flux.coef[pk] * s * (flux.ustar[pk] - vstar.dot(flux.axis[pk]));
        }
        parts.a[i] = acc;
        parts.vhalf[i] = vstar;
        parts.dedt[i] = de;
    });
}

}  // namespace rsph
