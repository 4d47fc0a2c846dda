#pragma once
// Pair forces: each particle gathers over its partners. A pair's interaction is a pure function of
// the pair taken in canonical order (left = lower ID = b, right = higher ID = a, axis from b to a,
// eq. 26), so both particles of a pair compute bitwise the same numbers: momentum (and, with the
// time-centred update, energy) is conserved to round-off, and no per-pair storage is needed.
//   acceleration: eq. (10) / eq. (23)
//   time-centred velocity: eq. (25), x*_a = v_a + dt/2 a_a (or v_a + dt a_a, or v_a)
//   energy rate: eq. (11) (SPH) / eq. (24) (GSPH, RSPH)
#include <cmath>
#include <vector>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/candidates.hpp"
#include "riemann/primitive.hpp"
#include "schemes/gsph.hpp"
#include "schemes/rsph.hpp"
#include "schemes/scheme_config.hpp"
#include "schemes/sph.hpp"

namespace rsph {

template <int D>
struct PairInteraction {
    Vec<D> axis;       // unit vector from left to right
    double coef;       // acceleration of right = -m_left * coef * axis; of left = +m_right * coef * axis
    double ustar;      // v* . axis (GSPH/RSPH)
    double viscosity;  // Pi_ab (SPH)
    double dw;         // dW/dr(r, (h_a + h_b)/2) (SPH)
};

template <int D>
AxisSlopes axis_slopes(const Particles<D>& parts, std::size_t i, const Vec<D>& axis) {
    return {parts.grad_rho[i].dot(axis), axis.dot(parts.grad_v[i] * axis), parts.grad_p[i].dot(axis)};
}

// The interaction of the pair (b = left, a = right); callers pass the canonical order.
template <int D, class Kernel>
PairInteraction<D> pair_interaction(const Particles<D>& parts, const Box<D>& box, const SchemeConfig& cfg, double dt,
                                    double eps, std::uint32_t b, std::uint32_t a) {
    PairInteraction<D> out;
    const Vec<D> dx = box.displacement(parts.x[a], parts.x[b]);
    const double r = dx.norm();
    out.axis = dx / r;
    if (cfg.kind == SchemeKind::sph) {
        const double vx = (parts.v[a] - parts.v[b]).dot(dx);
        const SphSide sa{parts.rho[a], parts.p[a], parts.c[a], parts.h[a]};
        const SphSide sb{parts.rho[b], parts.p[b], parts.c[b], parts.h[b]};
        out.viscosity = monaghan_viscosity(sa, sb, vx, r * r, cfg.sph);
        out.dw = Kernel::dw_dr(r, 0.5 * (sa.h + sb.h));
        out.coef = sph_pair_coefficient(sa, sb, out.viscosity, out.dw);
        out.ustar = 0.0;
        return out;
    }
    // eqs. (27)-(33): left = b, right = a
    riemann::Primitive L{parts.rho[b], parts.v[b].dot(out.axis), parts.p[b]};
    riemann::Primitive R{parts.rho[a], parts.v[a].dot(out.axis), parts.p[a]};
    riemann::StarState s;
    if (cfg.kind == SchemeKind::gsph) {
        if (cfg.gsph.order == 2)
            linear_interface_states(L, R, axis_slopes(parts, b, out.axis), axis_slopes(parts, a, out.axis), r);
        s = gsph_star_state(L, R, cfg.gamma, cfg.solver);
    } else {
        s = rsph_sampled_state(L, R, cfg.gamma, cfg.solver, r, dt, eps);
    }
    // eq. (23): p* [grad W(h_a)/rho_a^2 + grad W(h_b)/rho_b^2]
    const double g = Kernel::dw_dr(r, parts.h[a]) / (parts.rho[a] * parts.rho[a]) +
                     Kernel::dw_dr(r, parts.h[b]) / (parts.rho[b] * parts.rho[b]);
    out.coef = s.p * g;
    out.ustar = s.u;
    out.viscosity = 0.0;
    out.dw = 0.0;
    return out;
}

template <int D, class Kernel>
void pair_forces(Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb, const SchemeConfig& cfg,
                 double dt, double eps, const Vec<D>& body = Vec<D>::Zero()) {
    // The velocity that moves the particle: x* = v + f dt a with f = 0 (forward Euler),
    // 1 (symplectic Euler: the new velocity) or 1/2 (time-centred, eq. 25).
    const double f = cfg.integrator == Integrator::time_centred       ? 0.5
                     : cfg.integrator == Integrator::symplectic_euler ? 1.0
                                                                      : 0.0;
    const bool sph = cfg.kind == SchemeKind::sph;
    parallel_for_chunks(parts.size(), [&](std::size_t begin, std::size_t end) {
        std::vector<PairInteraction<D>> pi;
        std::vector<double> sign;
        for (std::size_t i = begin; i < end; ++i) {
            if (parts.kind[i] != ParticleKind::fluid) {
                parts.a[i].setZero();
                parts.dedt[i] = 0.0;
                parts.vhalf[i] = parts.v[i];
                continue;
            }
            const auto& list = nb.list[i];
            pi.resize(list.size());
            sign.resize(list.size());
            Vec<D> acc = body;  // gravity: works on the kinetic energy only
            for (std::size_t k = 0; k < list.size(); ++k) {
                const std::uint32_t j = list[k];
                const bool right = parts.id[i] > parts.id[j];
                const auto ii = static_cast<std::uint32_t>(i);
                pi[k] = right ? pair_interaction<D, Kernel>(parts, box, cfg, dt, eps, j, ii)
                              : pair_interaction<D, Kernel>(parts, box, cfg, dt, eps, ii, j);
                sign[k] = right ? 1.0 : -1.0;
                acc -= (parts.m[j] * pi[k].coef * sign[k]) * pi[k].axis;
            }
            const Vec<D> vstar = parts.v[i] + (f * dt) * acc;
            double de = 0.0;
            for (std::size_t k = 0; k < list.size(); ++k) {
                const std::uint32_t j = list[k];
                const double s = sign[k];
                if (sph) {
                    const SphSide si{parts.rho[i], parts.p[i], parts.c[i], parts.h[i]};
                    const SphSide sj{parts.rho[j], parts.p[j], parts.c[j], parts.h[j]};
                    de += parts.m[j] * s * (parts.v[i] - parts.v[j]).dot(pi[k].axis) *
                          sph_energy_factor(si, sj, pi[k].viscosity, pi[k].dw, cfg.sph.energy_form);
                } else {
                    de -= parts.m[j] * pi[k].coef * s * (pi[k].ustar - vstar.dot(pi[k].axis));
                }
            }
            parts.a[i] = acc;
            parts.vhalf[i] = vstar;
            parts.dedt[i] = de;
        }
    });
}

}  // namespace rsph
