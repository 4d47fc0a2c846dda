#pragma once
// A scalar reference for the pair-force stage's batched rows (stages/pair_batch.hpp): the pair's
// numbers computed one pair at a time from the particle arrays, the way the stage did before it
// had one pure pair function per scheme (schemes/pair_value.hpp). test_pair_batch.cpp checks that
// the two agree bitwise.
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "riemann/primitive.hpp"
#include "schemes/gsph.hpp"
#include "schemes/rsph.hpp"
#include "schemes/scheme_config.hpp"
#include "schemes/sph.hpp"
#include "stages/gradients.hpp"
#include "stages/pair_forces.hpp"
#include "stages/partner_state.hpp"

namespace rsph::test {

template <int D>
struct PairInteraction {
    Vec<D> axis;       // unit vector from left to right
    double coef;       // acceleration of right = -m_left * coef * axis; of left = +m_right * coef * axis
    double ustar;      // v* . axis (GSPH/RSPH)
    double viscosity;  // Pi_ab (SPH)
    double dw;         // dW/dr(r, (h_a + h_b)/2) (SPH)
};

// particle_wave_inputs() and particle_kernel_term() (stages/partner_state.hpp) of every particle,
// as separate arrays: the inputs of the scalar pair function below.
template <int D>
void compute_wave_inputs(const Particles<D>& parts, double gamma, std::vector<riemann::WaveInputs>& waves) {
    waves.resize(parts.size());
    parallel_for(parts.size(), [&](std::size_t i) { waves[i] = particle_wave_inputs(parts, i, gamma); });
}

template <int D, class Kernel>
void compute_kernel_terms(const Particles<D>& parts, std::vector<KernelTerm>& terms, double gradient_scale) {
    terms.resize(parts.size());
    parallel_for(parts.size(), [&](std::size_t i) { terms[i] = kernel_term<Kernel>(parts.h[i], parts.rho[i], gradient_scale); });
}

// The interaction of the pair (b = left, a = right), one pair at a time, written out from the
// particle arrays and the solvers without the schemes' pair functions.
// Callers pass the canonical order and dx = x_a - x_b (minimum image), r = |dx|.
// `waves`: per-particle wave inputs where pair_states_are_particle_states(cfg), else null;
// `terms`: per-particle kernel factors (GSPH/RSPH), else null; `grad`: the gradients (GSPH order 2).
template <int D, class Kernel>
PairInteraction<D> pair_interaction(const Particles<D>& parts, const SchemeConfig& cfg, double dt, double eps,
                                    std::uint32_t b, std::uint32_t a, const Vec<D>& dx, double r,
                                    const riemann::WaveInputs* waves = nullptr,
                                    const KernelTerm* terms = nullptr,
                                    const PrimitiveGradients<D>* grad = nullptr) {
    PairInteraction<D> out;
    out.axis = dx / r;
    if (cfg.kind == SchemeKind::sph) {
        const double vx = (parts.v[a] - parts.v[b]).dot(dx);
        const SphSide sa{parts.rho[a], parts.p[a], parts.c[a], parts.h[a]};
        const SphSide sb{parts.rho[b], parts.p[b], parts.c[b], parts.h[b]};
        out.viscosity = monaghan_viscosity(sa, sb, vx, r * r, cfg.sph);
        out.dw = Kernel::dw_dr(r, 0.5 * (sa.h + sb.h)) * cfg.gradient_scale;
        out.coef = sph_pair_coefficient(sa, sb, out.viscosity, out.dw);
        out.ustar = 0.0;
        return out;
    }
    // eqs. (27)-(33): left = b, right = a
    riemann::Primitive L{parts.rho[b], parts.v[b].dot(out.axis), parts.p[b]};
    riemann::Primitive R{parts.rho[a], parts.v[a].dot(out.axis), parts.p[a]};
    riemann::StarState s;
    if (waves) {
        s = cfg.kind == SchemeKind::gsph
                ? gsph_star_state(L, R, waves[b], waves[a], cfg.gamma, cfg.solver)
                : rsph_sampled_state(L, R, waves[b], waves[a], cfg.gamma, cfg.solver, r, dt, eps);
    } else if (cfg.kind == SchemeKind::gsph) {
        if (cfg.gsph.order == 2)
            linear_interface_states(L, R, axis_slopes(*grad, b, out.axis), axis_slopes(*grad, a, out.axis), r);
        s = gsph_star_state(L, R, cfg.gamma, cfg.solver);
    } else {
        s = rsph_sampled_state(L, R, riemann::wave_inputs(L, cfg.gamma), riemann::wave_inputs(R, cfg.gamma), cfg.gamma,
                               cfg.solver, r, dt, eps);
    }
    // eq. (23): p* [grad W(h_a)/rho_a^2 + grad W(h_b)/rho_b^2]
    const double g = terms ? Kernel::dw_dr(r, terms[a].inv_h, terms[a].k) + Kernel::dw_dr(r, terms[b].inv_h, terms[b].k)
                           : (Kernel::dw_dr(r, parts.h[a]) / (parts.rho[a] * parts.rho[a]) +
                              Kernel::dw_dr(r, parts.h[b]) / (parts.rho[b] * parts.rho[b])) *
                                 cfg.gradient_scale;
    out.coef = s.p * g;
    out.ustar = s.u;
    out.viscosity = 0.0;
    out.dw = 0.0;
    return out;
}

}  // namespace rsph::test
