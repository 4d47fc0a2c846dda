#pragma once
// Pair forces: each particle gathers over its partners. A pair's interaction is its scheme's pair
// function (schemes/pair_value.hpp) of the pair taken in canonical order, so both particles of a
// pair compute bitwise the same numbers: momentum (and, with the time-centred update, energy) is
// conserved to round-off.
//
// Each pair is evaluated once where both particles lie in the same block of consecutive
// (spatially sorted) particles: the lower one computes it and leaves it in the higher one's inbox,
// which the higher one reads in list order (lists are ascending, so deliveries arrive in the
// order they are read). Pairs across blocks are evaluated from both sides. Either way a particle
// sums bitwise the same numbers in the same order, so the result does not depend on the blocks
// or the thread count; only the work does (about half the Riemann solves and kernel exps).
//   acceleration: eq. (10) / eq. (23)
//   time-centred velocity: eq. (25), x*_a = v_a + dt/2 a_a (or v_a + dt a_a, or v_a)
//   energy rate: eq. (11) (SPH) / eq. (24) (GSPH, RSPH)
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/vector_clones.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/neighbour_lists.hpp"
#include "riemann/primitive.hpp"
#include "schemes/gsph.hpp"
#include "schemes/rsph.hpp"
#include "schemes/scheme_config.hpp"
#include "schemes/sph.hpp"
#include "stages/gradients.hpp"
#include "stages/pair_batch.hpp"
#include "stages/partner_state.hpp"

namespace rsph {

template <int D>
AxisSlopes axis_slopes(const PrimitiveGradients<D>& grad, std::size_t i, const Vec<D>& axis) {
    return {grad.rho[i].dot(axis), axis.dot(grad.v[i] * axis), grad.p[i].dot(axis)};
}

// Particles per block of the pair-once evaluation: large enough that most pairs fall inside one
// block, small enough that a block's inbox (~40 pairs per particle) stays in cache.
inline constexpr std::size_t pair_block_size = 2048;

namespace detail {

template <int D>
struct PairEntry {
    static constexpr std::uint32_t from_inbox = ~std::uint32_t{0};
    std::uint32_t j;
    double sign;  // +1: this particle is the right one of the pair
    Vec<D> axis;
    PairValue value;    // what the higher particle of an in-block pair reads from its inbox
    std::uint32_t row;  // its row in the batch, or from_inbox
    bool deliver;       // leave the value in j's inbox (j a higher particle of the same block)
};

template <int D>
struct PairBlockScratch {
    std::vector<std::uint32_t> read, fill;  // per block particle: next slot to read / to fill
    std::vector<PairValue> inbox;
    std::vector<PairEntry<D>> entries;
    PairBatch batch;
};

}  // namespace detail

// The pair-force stage: the per-particle inputs once, then run_block() for each block of
// consecutive particles, in any order or concurrently (a block writes only its own particles).
// Particles with skip[i] set (a distributed run's halo copies, whose forces lack partners and
// which their owners compute) get none: their pairs with the others are evaluated from the
// others' side, so every other particle's sum is unchanged.
template <int D, class Kernel>
class PairForces {
public:
    using Scratch = detail::PairBlockScratch<D>;

    PairForces(Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb, const SchemeConfig& cfg,
               double dt, double eps, const Vec<D>& body, PairForceWork<D>& work, const PrimitiveGradients<D>* grad,
               const std::uint8_t* skip = nullptr)
        : parts_(parts), box_(box), nb_(nb), cfg_(cfg), dt_(dt), eps_(eps), body_(body), grad_(grad), skip_(skip) {
        waves_ = pair_states_are_particle_states(cfg);
        if (!work.current) pack_partner_states<D, Kernel>(parts, cfg, work.partners);
        work.current = false;  // the states change with this step
        ps_ = work.partners.data();
        // The velocity that moves the particle: x* = v + f dt a with f = 0 (forward Euler),
        // 1 (symplectic Euler: the new velocity) or 1/2 (time-centred, eq. 25).
        f_ = cfg.integrator == Integrator::time_centred       ? 0.5
             : cfg.integrator == Integrator::symplectic_euler ? 1.0
                                                              : 0.0;
    }

    [[RSPH_VECTOR_CLONES]] void run_block(std::size_t b0, std::size_t b1, Scratch& w) const {
        auto& parts = parts_;
        const auto& nb = nb_;
        const auto& cfg = cfg_;
        const double dt = dt_;
        const bool sph = cfg.kind == SchemeKind::sph;
        auto is_fluid = [&](std::size_t i) { return parts.kind[i] == ParticleKind::fluid; };
        // computes its own pairs (so a lower one in the block leaves them in its inbox)
        auto computed = [&](std::size_t i) { return is_fluid(i) && !(skip_ && skip_[i]); };
        // Inbox slots of j: at most one per entry of its list in [b0, j) (each pair is in both lists).
        const std::size_t nb_block = b1 - b0;
        w.read.resize(nb_block);
        w.fill.resize(nb_block);
        std::uint32_t slots = 0;
        for (std::size_t j = b0; j < b1; ++j) {
            const auto& l = nb.list[j];
            const auto first = std::lower_bound(l.begin(), l.end(), static_cast<std::uint32_t>(b0));
            const auto last = std::lower_bound(first, l.end(), static_cast<std::uint32_t>(j));
            w.read[j - b0] = w.fill[j - b0] = slots;
            slots += static_cast<std::uint32_t>(last - first);
        }
        w.inbox.resize(slots);

        PairBatch& batch = w.batch;
        for (std::size_t i = b0; i < b1; ++i) {
            if (!computed(i)) {  // a ghost: its vhalf is its motion, set by its boundary layer (integrate.hpp)
                parts.a[i].setZero();
                parts.dedt[i] = 0.0;
                continue;
            }
            const auto ii = static_cast<std::uint32_t>(i);
            // The partners in list order: the values the lower partners in the block left in the
            // inbox, the rest gathered into the batch and evaluated together.
            w.entries.clear();
            batch.reserve(nb.list[i].size());
            batch.rows = 0;
            // The partner test (neighbours/neighbour_lists.hpp; i is fluid, so every j but i may
            // interact), on the packed states.
            const Vec<D> xi = parts.x[i];
            const double hi = parts.h[i];
            const std::uint64_t idi = parts.id[i];
            for (const std::uint32_t j : nb.list[i]) {
                if (j == ii) continue;
                const PartnerState<D>& q = ps_[j];
                const Vec<D> dx = box_.displacement(xi, q.x);
                const double r2 = dx.squaredNorm();
                if (!within_support<Kernel>(r2, hi, q.h)) continue;
                const double r = std::sqrt(r2);
                // The pair's orientation is a coin toss per partner: kept out of branches (a
                // multiplication by +-1 is exact, so dxc is bitwise dx or -dx).
                const bool right = idi > q.id;
                const double sign = static_cast<double>(2 * static_cast<int>(right) - 1);
                const Vec<D> dxc = sign * dx;  // x_right - x_left, as the pair function sees it
                detail::PairEntry<D> e{j, sign, dxc / r, {}, detail::PairEntry<D>::from_inbox, false};
                const bool in_block_partner = j >= b0 && j < b1 && computed(j);
                if (in_block_partner && j < i) {
                    e.value = w.inbox[w.read[i - b0]++];  // computed by j, the lower one
                } else {
                    e.row = static_cast<std::uint32_t>(batch.rows++);
                    e.deliver = in_block_partner;
                    gather_row(batch, e.row, right ? j : ii, right ? ii : j, e.axis, dxc, r);
                }
                w.entries.push_back(e);
            }
            evaluate_pair_batch<Kernel>(batch, cfg, dt, eps_);
            Vec<D> acc = body_;  // gravity: works on the kinetic energy only
            for (auto& e : w.entries) {
                if (e.row != detail::PairEntry<D>::from_inbox) {
                    e.value = {batch.coef[e.row], batch.ustar[e.row], batch.viscosity[e.row], batch.dw[e.row]};
                    if (e.deliver) w.inbox[w.fill[e.j - b0]++] = e.value;
                }
                acc -= (parts.m[e.j] * e.value.coef * e.sign) * e.axis;
            }
            const Vec<D> vstar = parts.v[i] + (f_ * dt) * acc;
            double de = 0.0;
            if (sph) {
                const double own = parts.p[i] / (parts.rho[i] * parts.rho[i]);
                for (const auto& e : w.entries)
                    de += sph_energy_term(e.value, parts.m[e.j], e.sign, (parts.v[i] - ps_[e.j].v).dot(e.axis), own,
                                          cfg.sph.energy_form);
            } else {
                for (const auto& e : w.entries)
                    de += godunov_energy_term(e.value, parts.m[e.j], e.sign, vstar.dot(e.axis));
            }
            parts.a[i] = acc;
            parts.vhalf[i] = vstar;
            parts.dedt[i] = de;
        }
    }

    // Row k of the batch: the inputs of pair (b = left, a = right) of its scheme's pair function.
    void gather_row(PairBatch& B, std::size_t k, std::uint32_t b, std::uint32_t a, const Vec<D>& axis,
                    const Vec<D>& dx, double r) const {
        B.r[k] = r;
        const std::array<const PartnerState<D>*, 2> side{ps_ + b, ps_ + a};
        if (cfg_.kind == SchemeKind::sph) {
            B.vx[k] = (side[1]->v - side[0]->v).dot(dx);
            for (int s = 0; s < 2; ++s) {
                const PartnerState<D>& q = *side[s];
                B.rho[s][k] = q.rho;
                B.p[s][k] = q.p;
                B.c[s][k] = q.c;
                B.h[s][k] = q.h;
            }
            return;
        }
        for (int s = 0; s < 2; ++s) {
            const PartnerState<D>& q = *side[s];
            B.rho[s][k] = q.rho;
            B.u[s][k] = q.v.dot(axis);
            B.p[s][k] = q.p;
            B.inv_h[s][k] = q.inv_h;
            B.k[s][k] = q.k;
            if (waves_) {
                B.sqrt_rho[s][k] = q.sqrt_rho;
                B.c2[s][k] = q.c2;
                B.c[s][k] = q.c_wave;
            } else {
                const AxisSlopes sl = axis_slopes(*grad_, s == 0 ? b : a, axis);
                B.slope_rho[s][k] = sl.rho;
                B.slope_u[s][k] = sl.u;
                B.slope_p[s][k] = sl.p;
            }
        }
    }

private:
    Particles<D>& parts_;
    const Box<D>& box_;
    const NeighbourCandidates& nb_;
    const SchemeConfig& cfg_;
    double dt_, eps_;
    Vec<D> body_;
    const PrimitiveGradients<D>* grad_;
    const std::uint8_t* skip_;
    bool waves_ = false;  // the per-particle wave inputs serve (pair_states_are_particle_states)
    const PartnerState<D>* ps_ = nullptr;
    double f_ = 0.0;
};

template <int D, class Kernel>
void pair_forces(Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb, const SchemeConfig& cfg,
                 double dt, double eps, const Vec<D>& body, PairForceWork<D>& work,
                 const PrimitiveGradients<D>* grad = nullptr, std::size_t block = pair_block_size,
                 const std::uint8_t* skip = nullptr) {
    const PairForces<D, Kernel> stage(parts, box, nb, cfg, dt, eps, body, work, grad, skip);
    parallel_for_blocks<typename PairForces<D, Kernel>::Scratch>(
        parts.size(), block, [&](std::size_t b0, std::size_t b1, auto& scratch) { stage.run_block(b0, b1, scratch); });
}

}  // namespace rsph
