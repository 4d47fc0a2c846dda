#pragma once
// State of the ghosts of a solid wall at rest (no-slip, adiabatic), set after every density stage
// from the fluid around each ghost, after Adami, Hu & Adams (2012), J. Comput. Phys. 231, 7057:
//   p_w = sum_f W_wf [p_f + rho_f g.(x_w - x_f)] / sum_f W_wf    (hydrostatic with a body force g)
//   e_w = sum_f W_wf e_f / sum_f W_wf                            (adiabatic: no temperature jump)
//   v_w = -sum_f W_wf v_f / sum_f W_wf                           (no slip: the wall's velocity, 0,
//                                                                  is the mean of fluid and ghost)
// and rho_w = p_w / ((gamma - 1) e_w); W_wf = W(|x_w - x_f|, h_w) over the fluid within the
// ghost's support. The pair problem between a fluid particle and a ghost then sees the fluid
// mirrored: equal pressure and temperature, opposite velocity, so its interface velocity u*
// vanishes along every pair axis: the wall does no work on the gas and holds the pressure of the
// gas next to it, not a prescribed one. Mirroring e rather than rho keeps an isothermal
// hydrostatic ambient exact (the ghost's density follows its pressure, as the gas's does).
// A ghost with no fluid in reach keeps its last state. Ghosts do not move: their motion, vhalf
// (stages/integrate.hpp), is zero.
//
// A fluid particle that crossed the wall plane in a step is reflected back (position and normal
// velocity): none passes the wall, and the reflected particle is closer to where it was before
// the step than the step took it, so the neighbour lists' skin still covers it.
#include "core/box.hpp"
#include "core/eos.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/candidates.hpp"

namespace rsph {

// The mirrored state of wall ghost w from its candidate list (ascending, so the sums run in one
// fixed order whatever the thread count). Unchanged if no fluid is in reach.
template <int D, class Kernel>
void mirror_wall_state(Particles<D>& p, const Box<D>& box, const NeighbourCandidates& cand, const IdealGas& eos,
                       const Vec<D>& body, std::size_t w) {
    const double support = Kernel::support(p.h[w]);
    double sw = 0.0, sp = 0.0, se = 0.0;
    Vec<D> sv = Vec<D>::Zero();
    for (const std::uint32_t f : cand.list[w]) {
        if (p.kind[f] != ParticleKind::fluid) continue;
        const Vec<D> d = box.displacement(p.x[w], p.x[f]);
        const double r = d.norm();
        if (r >= support) continue;
        const double wk = Kernel::w(r, p.h[w]);
        sw += wk;
        sp += wk * (p.p[f] + p.rho[f] * body.dot(d));
        se += wk * p.e[f];
        sv += wk * p.v[f];
    }
    if (!(sw > 0.0)) return;
    p.p[w] = sp / sw;
    p.e[w] = se / sw;
    p.rho[w] = p.p[w] / ((eos.gamma - 1.0) * p.e[w]);
    p.v[w] = -sv / sw;
    p.c[w] = eos.sound_speed(p.rho[w], p.p[w]);
}

// Every wall ghost (ParticleKind::wall); each writes only its own state and reads only fluid.
template <int D, class Kernel>
void mirror_wall_states(Particles<D>& p, const Box<D>& box, const NeighbourCandidates& cand, const IdealGas& eos,
                        const Vec<D>& body) {
    parallel_for(p.size(), [&](std::size_t i) {
        if (p.kind[i] != ParticleKind::wall) return;
        p.vhalf[i] = Vec<D>::Zero();
        mirror_wall_state<D, Kernel>(p, box, cand, eos, body, i);
    });
}

// Fluid particle i, if it lies below the wall plane x[axis] = position (the fluid is above it),
// reflected back across it.
template <int D>
void reflect_off_wall(Particles<D>& p, std::size_t i, int axis, double position) {
    if (p.kind[i] != ParticleKind::fluid || !(p.x[i][axis] < position)) return;
    p.x[i][axis] = 2.0 * position - p.x[i][axis];
    p.v[i][axis] = -p.v[i][axis];
    p.vhalf[i][axis] = -p.vhalf[i][axis];
}

}  // namespace rsph
