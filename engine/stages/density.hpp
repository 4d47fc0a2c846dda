#pragma once
// Summation density, eq. (8), with the smoothing length made consistent with it:
//   h_a = h_factor * (m_a / rho_a)^(1/d),   rho_a = sum_b m_b W(|x_ab|, h_a)
// solved per particle by a safeguarded Newton iteration on h. Boundary particles keep their
// prescribed state. Afterwards p and c follow from the equation of state.
// The iteration starts from h as the integration left it, extrapolated with dh/dt of the last
// step (stages/integrate.hpp); the solve then updates dh/dt with what the extrapolation missed.
// On smooth flow the first sum is then within the linearised step of the root, so one sum per
// particle suffices instead of two or three; the root, and so the result, is the same to the
// tolerance whatever the start.
// The sums run over a's candidate list; entries beyond the support add exactly zero, so the result
// does not depend on how much longer than needed the list is (neighbours/candidates.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/box.hpp"
#include "core/eos.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/unset.hpp"
#include "core/vector_clones.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/kdtree.hpp"

namespace rsph {

// h_factor, tolerance and max_iterations from the keys (make_context()); the margin is the engine's.
struct DensityParams {
    double h_factor = unset_parameter;   // h = h_factor (m/rho)^(1/d); see docs/design.md, "Smoothing length"
    double tolerance = unset_parameter;  // relative residual of the h-rho relation
    int max_iterations = 0;
    double search_margin = 1.05;         // candidate radius = margin * support(h)
};

struct DensityDiagnostics {
    std::size_t requeried = 0;      // particles whose h outgrew their candidate radius
    std::size_t not_converged = 0;  // particles that hit max_iterations
    int max_iterations_used = 0;
    std::size_t evaluations = 0;    // density sums evaluated, all particles
};

template <int D>
double h_from_density(double m, double rho, double h_factor) {
    return h_factor * std::pow(m / rho, 1.0 / D);
}

// The density stage in two parts, so that a task graph can run the first pass block by block:
// solve_range() for any split of the particles, then finish() once.
template <int D, class Kernel>
class SummationDensity {
public:
    // skip (optional): particles not solved (a distributed run's halo copies, which take their
    // owners' results afterwards).
    SummationDensity(Particles<D>& parts, const Box<D>& box, KdTree<D>& tree, NeighbourCandidates& cand,
                     const DensityParams& prm, const IdealGas& eos, double dt_moved, const std::uint8_t* skip = nullptr)
        : parts_(parts), box_(box), tree_(tree), cand_(cand), prm_(prm), eos_(eos), dt_moved_(dt_moved), skip_(skip), need_(parts.size(), 0.0),
          hf_d_(std::pow(prm.h_factor, D)), taylor_step_(0.1 * std::sqrt(prm.tolerance)) {}

    // First pass over [begin, end): true if every particle there was solved (none waits for a
    // re-query in finish()).
    bool solve_range(std::size_t begin, std::size_t end) {
        Scratch& s = scratch_.local();
        bool all = true;
        for (std::size_t a = begin; a < end; ++a) all = solve(a, s) && all;
        return all;
    }

    // Particles whose lists fell short: re-query them and solve again (each
    // round widens the lists, so this ends). Then the diagnostics of the whole stage.
    DensityDiagnostics finish() {
        const std::size_t n = parts_.size();
        while (true) {
            std::vector<std::uint32_t> redo;
            for (std::size_t a = 0; a < n; ++a)
                if (need_[a] > 0.0) redo.push_back(static_cast<std::uint32_t>(a));
            if (redo.empty()) break;
            parallel_for_chunks(redo.size(), [&](std::size_t begin, std::size_t end) {
                Scratch& s = scratch_.local();
                for (std::size_t k = begin; k < end; ++k) {
                    const std::size_t a = redo[k];
                    const double radius = std::max(need_[a], Kernel::support(parts_.h[a])) * prm_.search_margin;
                    need_[a] = -1.0;
                    requery(tree_, parts_.x, a, radius, cand_);
                    solve(a, s);
                }
            });
        }
        // Counts summed in any order: integers, so exact. A particle solved again after a
        // re-query counts the sums of its last attempt.
        DensityDiagnostics diag;
        diag.requeried = parallel_count(n, [&](std::size_t a) { return need_[a] < 0.0 ? 1 : 0; });
        for (const Counts& c : counts_) {
            diag.not_converged += c.failed;
            diag.evaluations += c.evaluations;
            diag.max_iterations_used = std::max(diag.max_iterations_used, c.max_iterations);
        }
        return diag;
    }

    // Whether particle a was re-queried in finish() (its list changed).
    bool requeried(std::size_t a) const { return need_[a] < 0.0; }

private:
    // per thread: a's distances and masses, then the kernel values of one sum
    struct Scratch {
        std::vector<double> r, m, w, dwdh;
    };
    struct Counts {
        std::size_t failed = 0, evaluations = 0;
        int max_iterations = 0;
    };

    // Solve particle a from h[a] (the extrapolated h); false (with need_[a] set) if its list does not cover an
    // iterate's support. The iteration only reads the list, so a re-run after a re-query repeats
    // the same iterates.
    [[RSPH_VECTOR_CLONES]] bool solve(std::size_t a, Scratch& s) {
        if (skip_ && skip_[a]) return true;
        if (parts_.kind[a] != ParticleKind::fluid) {  // prescribed state; its list must still cover h
            if (Kernel::support(parts_.h[a]) > cand_.guaranteed(a)) {
                need_[a] = Kernel::support(parts_.h[a]);
                return false;
            }
            return true;
        }
        const double guaranteed = cand_.guaranteed(a);
        const auto& list = cand_.list[a];
        const std::size_t nl = list.size();
        s.r.resize(nl);
        s.m.resize(nl);
        s.w.resize(nl);
        s.dwdh.resize(nl);
        const auto& r = s.r;
        for (std::size_t k = 0; k < nl; ++k) {
            s.r[k] = box_.displacement(parts_.x[a], parts_.x[list[k]]).norm();
            s.m[k] = parts_.m[list[k]];
        }
        const double ma = parts_.m[a];
        double h = parts_.h[a];
        double rho = 0.0;
        double h_of_rho = h;  // the h that `rho` was summed with
        // Bracket of the root of g(h) = rho(h) - m (h_factor/h)^d: g < 0 at lo, g > 0 at hi.
        // The truncated kernel makes rho(h) jump where a neighbour crosses 3h, so the root can
        // sit on a jump where |g| never falls below the tolerance; the bracket then closes on
        // the jump and the iteration stops there.
        // On a closed bracket the lower end is kept (the neighbour on the jump excluded), so that
        // round-off in the positions cannot flip the choice (Galilean invariance test).
        double lo = 0.0, hi = std::numeric_limits<double>::infinity(), rho_lo = 0.0;
        bool converged = false;
        int it = 0;
        for (; it < prm_.max_iterations; ++it) {
            if (Kernel::support(h) > guaranteed) {
                need_[a] = Kernel::support(h);
                return false;
            }
            double drho_dh = 0.0;
            rho = 0.0;
            const double inv_h = 1.0 / h, w0 = Kernel::w0(h);
            Kernel::w_and_dw_dh(s.r.data(), nl, inv_h, w0, s.w.data(), s.dwdh.data());
            for (std::size_t k = 0; k < nl; ++k) {
                rho += s.m[k] * s.w[k];
                drho_dh += s.m[k] * s.dwdh[k];
            }
            h_of_rho = h;
            const double target = ma * hf_d_ / std::pow(h, D);  // density the current h asks for
            const double g = rho - target;
            if (std::abs(g) <= prm_.tolerance * rho) {
                converged = true;
                break;
            }
            if (g < 0.0) {
                lo = h;
                rho_lo = rho;
            } else {
                hi = h;
            }
            if (hi - lo <= bracket_tolerance * h) {
                h_of_rho = lo;
                rho = rho_lo;
                converged = true;
                break;
            }
            const double dg = drho_dh + D * target / h;
            double h_new = dg > 0.0 ? h - g / dg : h_from_density<D>(ma, rho, prm_.h_factor);
            // A Newton step this small leaves a residual of order (dh/h)^2 << tolerance: take it
            // with the linearised density instead of one more sum, unless a neighbour crosses
            // the kernel's cut-off on the way (rho jumps there).
            if (dg > 0.0 && std::abs(h_new - h) <= taylor_step_ * h) {
                const double r_lo = Kernel::support(std::min(h, h_new)), r_hi = Kernel::support(std::max(h, h_new));
                if (r_hi > guaranteed) {  // the crossing test needs every neighbour out to r_hi
                    need_[a] = r_hi;
                    return false;
                }
                bool crosses = false;
                for (const double rk : r) crosses = crosses || (rk >= r_lo && rk <= r_hi);
                if (!crosses) {
                    rho += drho_dh * (h_new - h);
                    h_of_rho = h_new;
                    converged = true;
                    break;
                }
            }
            h_new = std::clamp(h_new, 0.7 * h, 1.3 * h);  // safeguard: bounded steps
            if (!(h_new > lo && h_new < hi)) h_new = std::isfinite(hi) ? 0.5 * (lo + hi) : h_new;
            h = h_new;
        }
        Counts& c = counts_.local();
        c.max_iterations = std::max(c.max_iterations, it);
        c.evaluations += static_cast<std::size_t>(it) + 1;
        c.failed += converged ? 0 : 1;
        // dh/dt over the last step: the extrapolated rate plus its miss (a repeated solve without a
        // move adds nothing).
        if (dt_moved_ > 0.0) parts_.dhdt[a] += (h_of_rho - parts_.h[a]) / dt_moved_;
        parts_.h[a] = h_of_rho;  // consistent with rho even if the iteration did not converge
        parts_.rho[a] = rho;
        parts_.p[a] = eos_.pressure(rho, parts_.e[a]);
        parts_.c[a] = eos_.sound_speed(rho, parts_.p[a]);
        return true;
    }

    Particles<D>& parts_;
    const Box<D>& box_;
    KdTree<D>& tree_;
    NeighbourCandidates& cand_;
    const DensityParams& prm_;
    const IdealGas eos_;
    const double dt_moved_;  // the step the particles moved since the last solve (0: none)
    const std::uint8_t* skip_;
    // > 0: the radius particle a's list must cover before it can be solved (its list is
    // re-queried); < 0: re-queried, solved
    std::vector<double> need_;
    const double hf_d_;
    static constexpr double bracket_tolerance = 1e-13;
    const double taylor_step_;
    tbb::enumerable_thread_specific<Counts> counts_;
    tbb::enumerable_thread_specific<Scratch> scratch_;
};

template <int D, class Kernel>
DensityDiagnostics summation_density(Particles<D>& parts, const Box<D>& box, KdTree<D>& tree,
                                     NeighbourCandidates& cand, const DensityParams& prm,
                                     const IdealGas& eos, double dt_moved = 0.0, const std::uint8_t* skip = nullptr) {
    SummationDensity<D, Kernel> stage(parts, box, tree, cand, prm, eos, dt_moved, skip);
    parallel_for_chunks(parts.size(), [&](std::size_t begin, std::size_t end) { stage.solve_range(begin, end); });
    return stage.finish();
}

}  // namespace rsph
