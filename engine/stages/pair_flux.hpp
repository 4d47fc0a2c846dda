#pragma once
// Pair-flux evaluation: one pass over the unique pairs, each computing the pair's symmetric
// interaction with the scheme's pure pair function. Every pair is evaluated once, in canonical
// orientation (left = b, right = a, axis from b to a, eq. 26), so both particles of the pair later
// read the same numbers: momentum (and, with the time-centred update, energy) is conserved to
// round-off.
#include <cmath>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/pair_list.hpp"
#include "riemann/primitive.hpp"
#include "schemes/gsph.hpp"
#include "schemes/rsph.hpp"
#include "schemes/scheme_config.hpp"
#include "schemes/sph.hpp"

namespace rsph {

template <int D>
struct PairFluxes {
    std::vector<Vec<D>> axis;     // unit vector from left to right
    std::vector<double> coef;     // force factor: acceleration of right = -m_left * coef * axis
    std::vector<double> ustar;    // v* . axis (GSPH/RSPH)
    std::vector<double> viscosity;  // Pi_ab (SPH)
    std::vector<double> dw;         // dW/dr(r, (h_a + h_b)/2) (SPH)

    void resize(std::size_t n, bool sph) {
        axis.resize(n);
        coef.resize(n);
        ustar.resize(sph ? 0 : n);
        viscosity.resize(sph ? n : 0);
        dw.resize(sph ? n : 0);
    }
};

template <int D>
AxisSlopes axis_slopes(const Particles<D>& parts, std::size_t i, const Vec<D>& axis) {
    return {parts.grad_rho[i].dot(axis), axis.dot(parts.grad_v[i] * axis), parts.grad_p[i].dot(axis)};
}

template <int D, class Kernel>
void evaluate_pair_fluxes(const Particles<D>& parts, const Box<D>& box, const PairList& pairs,
                          const SchemeConfig& cfg, double dt, double eps, PairFluxes<D>& out) {
    out.resize(pairs.size(), cfg.kind == SchemeKind::sph);
    parallel_for(pairs.size(), [&](std::size_t k) {
        const std::uint32_t b = pairs.left[k], a = pairs.right[k];
        const Vec<D> dx = box.displacement(parts.x[a], parts.x[b]);
        const double r = dx.norm();
        const Vec<D> axis = dx / r;
        out.axis[k] = axis;
        if (cfg.kind == SchemeKind::sph) {
            const double vx = (parts.v[a] - parts.v[b]).dot(dx);
            const SphSide sa{parts.rho[a], parts.p[a], parts.c[a], parts.h[a]};
            const SphSide sb{parts.rho[b], parts.p[b], parts.c[b], parts.h[b]};
            const double h = 0.5 * (sa.h + sb.h);
            out.viscosity[k] = monaghan_viscosity(sa, sb, vx, r * r, cfg.sph);
            out.dw[k] = Kernel::dw_dr(r, h);
            out.coef[k] = sph_pair_coefficient(sa, sb, out.viscosity[k], out.dw[k]);
            return;
        }
        // eqs. (27)-(33): left = b, right = a
        riemann::Primitive L{parts.rho[b], parts.v[b].dot(axis), parts.p[b]};
        riemann::Primitive R{parts.rho[a], parts.v[a].dot(axis), parts.p[a]};
        riemann::StarState s;
        if (cfg.kind == SchemeKind::gsph) {
            if (cfg.gsph.order == 2)
                linear_interface_states(L, R, axis_slopes(parts, b, axis), axis_slopes(parts, a, axis), r);
            s = gsph_star_state(L, R, cfg.gamma, cfg.solver);
        } else {
            s = rsph_sampled_state(L, R, cfg.gamma, cfg.solver, r, dt, eps);
        }
        // eq. (23): p* [grad W(h_a)/rho_a^2 + grad W(h_b)/rho_b^2]
        const double g = Kernel::dw_dr(r, parts.h[a]) / (parts.rho[a] * parts.rho[a]) +
                         Kernel::dw_dr(r, parts.h[b]) / (parts.rho[b] * parts.rho[b]);
        out.coef[k] = s.p * g;
        out.ustar[k] = s.u;
    });
}

}  // namespace rsph
