#pragma once
// Everything one time step reads and writes, and the stage bodies that the task graph runs.
// Each stage is a thin call into stages/ or neighbours/; it only reads and writes the arrays
// named in its comment.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "core/activity.hpp"
#include "core/box.hpp"
#include "core/spatial_sort.hpp"
#include "core/eos.hpp"
#include "core/particles.hpp"
#include "kernels/gaussian.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/kdtree.hpp"
#include "neighbours/neighbour_lists.hpp"
#include "riemann/sequence.hpp"
#include "schemes/scheme_config.hpp"
#include "stages/density.hpp"
#include "stages/gradients.hpp"
#include "stages/integrate.hpp"
#include "stages/pair_forces.hpp"
#include "stages/pairs_pass.hpp"
#include "stages/partner_state.hpp"
#include "stages/timestep.hpp"

namespace rsph {

enum class Stage : int { neighbours, density, pairs, timestep, gradients, pair_forces, integrate, boundaries, count };

inline const char* stage_name(Stage s) {
    static const char* names[] = {"neighbours", "density", "pairs",       "timestep",
                                  "gradients",  "pair_forces", "integrate", "boundaries"};
    return names[static_cast<int>(s)];
}

struct StageTimers {
    std::array<double, static_cast<int>(Stage::count)> seconds{};
    std::array<std::uint64_t, static_cast<int>(Stage::count)> calls{};
    std::uint64_t neighbour_rebuilds = 0;  // neighbour stages that queried every particle
};

template <int D, class Kernel = GaussianKernel<D>>
struct StepContext {
    using kernel = Kernel;
    static constexpr int dimension = D;

    // configuration
    Box<D> box;
    IdealGas eos;
    SchemeConfig scheme;
    DensityParams density;
    double cfl = 0.3;
    std::uint64_t sort_interval = 16;  // steps between spatial sorts (0: never)
    // Keep the neighbour candidates over steps while their skin covers the motion (see
    // neighbours/candidates.hpp); false: query them afresh every step. Same results either way.
    bool reuse_neighbours = true;
    double rebuild_fraction = 0.05;  // rebuild all lists when more than this fraction was re-queried or is fast
    double max_widening = 4.0;       // rebuild when a particle moved more than this many skins since the build
    std::size_t pair_block = pair_block_size;  // particles per block of the pair-once evaluation and the block graph
    // The step as a dataflow over blocks (graph/block_step.hpp) instead of one barrier per stage.
    bool block_graph = false;
    Vec<D> body_acceleration = Vec<D>::Zero();  // gravity on the fluid
    // The boundary layer, which the case owns (boundary/ holds the types it composes). Stages
    // know only fluid particles, which evolve, and ghosts, whose state and motion (vhalf) the
    // layer sets: ghost_states after every density stage (walls mirror the fluid, outlets hold
    // the ambient pressure), reading the fluid and the candidate lists; boundaries after each
    // step (inflow, exchanges with outlets, reflection at walls), which may add and remove
    // particles (which Particles::generation tracks).
    std::function<void(Particles<D>&, const NeighbourCandidates&)> ghost_states;
    bool has_ghost_states() const { return static_cast<bool>(ghost_states); }
    std::function<void(Particles<D>&)> boundaries;
    // Whether `boundaries` may move a particle further from where it was before the step than the
    // step itself did (then the neighbour lists are rebuilt after it, as their skin cannot tell).
    bool boundaries_move_particles = true;

    // state
    Particles<D> parts;
    double time = 0.0;
    std::uint64_t step = 0;  // steps taken
    double dt = 0.0;         // step being taken / last taken
    double dt_limit = 0.0;   // upper bound for the next dt (next output or end time)
    bool prepared = false;   // neighbours, h, rho, p, c are consistent with the positions

    // per-step work data
    KdTree<D> tree;
    NeighbourCandidates candidates;  // ascending candidate lists; every interacting pair is in both after the pairs stage
    NeighbourStats neighbour_stats;
    std::vector<double> vsig;  // per-particle signal speed, from the pairs stage
    PairForceWork<D> pair_work;  // scratch of the pair-force stage
    PrimitiveGradients<D> gradients;  // GSPH order 2 only
    DensityDiagnostics density_diag;   // of the last density stage
    DensityDiagnostics density_total;  // summed over the run (max for iterations)
    StageTimers timers;

    template <class F>
    void timed(Stage s, F&& f) {
        activity::enter_stage(stage_name(s), step, parts.size());  // named by an out-of-memory failure
        const auto t0 = std::chrono::steady_clock::now();
        f();
        activity::leave_stage();
        const auto t1 = std::chrono::steady_clock::now();
        timers.seconds[static_cast<int>(s)] += std::chrono::duration<double>(t1 - t0).count();
        timers.calls[static_cast<int>(s)] += 1;
    }

    bool rebuild_next = true;

    // reads x, h, candidates.moved; writes tree, candidates (and, every sort_interval steps, the
    // particle order). The candidates are rebuilt when particles were removed or reordered, when
    // the last density stage had to re-query many of them, when many moved fast (appended ones
    // count as fast) or the fastest moved more than max_widening skins (neighbours/candidates.hpp),
    // or always if reuse_neighbours is off; otherwise the lists are extended to the appended
    // particles and only the fast particles are re-queried.
    void stage_neighbours() {
        timed(Stage::neighbours, [&] {
            if (sort_interval && step % sort_interval == 0) {
                double hsum = 0.0;
                for (double hi : parts.h) hsum += hi;
                // Cells of a quarter support: a run of consecutive particles is a compact clump.
                spatial_sort(parts, 0.25 * Kernel::support(hsum / static_cast<double>(std::max<std::size_t>(1, parts.size()))));
            }
            bool rebuild = !reuse_neighbours || rebuild_next || !candidates.valid_for(parts.generation);
            MotionSinceBuild motion;
            if (!rebuild) {
                candidates.extend(parts.size());
                motion = motion_since_build(candidates);
                rebuild = static_cast<double>(motion.fast) > rebuild_fraction * static_cast<double>(parts.size()) ||
                          motion.max_moved > max_widening * candidates.min_skin;
            }
            if (rebuild) {
                tree.build(parts.x, box);
                query_candidates<D, Kernel>(tree, parts, density.search_margin, candidates);
                ++timers.neighbour_rebuilds;
                rebuild_next = false;
            } else {
                tree.extend(parts.x);
                refresh_fast<D, Kernel>(tree, parts, density.search_margin, motion, candidates);
            }
        });
    }
    // reads x, m, e, dt (the last step's), candidates; writes h, dhdt, rho, p, c
    void stage_density() {
        timed(Stage::density, [&] { record_density(summation_density<D, Kernel>(parts, box, tree, candidates, density, eos, dt)); });
        stage_ghost_states();
        prepared = true;
    }
    // reads x, h, rho, p, e, v of the fluid, candidates; writes the ghosts' state (the case's ghost_states)
    void stage_ghost_states() {
        if (!has_ghost_states()) return;
        timed(Stage::boundaries, [&] { update_ghost_states(); });
    }
    void update_ghost_states() {
        if (ghost_states) ghost_states(parts, candidates);
    }
    void record_density(const DensityDiagnostics& d) {
        density_diag = d;
        rebuild_next = static_cast<double>(d.requeried) > rebuild_fraction * static_cast<double>(parts.size());
        density_total.requeried += d.requeried;
        density_total.not_converged += d.not_converged;
        density_total.evaluations += d.evaluations;
        density_total.max_iterations_used = std::max(density_total.max_iterations_used, d.max_iterations_used);
    }
    // reads x, v, h, c, rho, p, id, kind, candidates; packs the partner records of the pair
    // forces (pair_work), completes the candidate lists with the extras and writes vsig, reading
    // the records' first line (stages/pairs_pass.hpp)
    void stage_pairs() {
        timed(Stage::pairs, [&] {
            pack_partner_states<D, Kernel>(parts, scheme, pair_work.partners);
            pair_work.current = true;
            neighbour_stats = signal_speeds_and_extras<D, Kernel>(parts, pair_work.partners.data(), box, candidates, vsig);
        });
    }
    // reads h, vsig; writes dt
    void stage_timestep() {
        timed(Stage::timestep, [&] { dt = std::min(cfl_time_step(parts, vsig, cfl), dt_limit); });
    }
    bool uses_gradients() const { return scheme.kind == SchemeKind::gsph && scheme.gsph.order == 2; }
    // reads x, v, m, rho, p, lists; writes gradients (GSPH order 2 only)
    void stage_gradients() {
        if (!uses_gradients()) return;
        timed(Stage::gradients, [&] { primitive_gradients<D, Kernel>(parts, box, candidates, gradients, scheme.gradient_scale); });
    }
    // One epsilon per step (Sec. 3.2), a pure function of the step number so restarts repeat it.
    double sample_epsilon() const {
        return riemann::sample_epsilon(scheme.rsph.sequence, step + 1, scheme.rsph.seed, scheme.rsph.sample_range);
    }
    // reads the partner records (pair_work, packed by the pairs stage; else packed here), m, v,
    // kind, gradients, lists, dt; writes a, vhalf, dedt
    void stage_pair_forces() {
        timed(Stage::pair_forces, [&] { pair_forces<D, Kernel>(parts, box, candidates, scheme, dt, sample_epsilon(), body_acceleration, pair_work,
                                                                  uses_gradients() ? &gradients : nullptr, pair_block); });
    }
    // reads vhalf, a, dedt, dhdt; writes x, v, e, h, candidates.moved
    void stage_integrate() {
        timed(Stage::integrate, [&] { integrate(parts, box, dt, candidates.path_lengths()); });
        finish_step();
    }
    void finish_step() {
        time += dt;
        ++step;
        prepared = false;
    }

    // reads and writes whatever the case's boundary conditions need. Removed particles invalidate
    // the neighbour lists through Particles::generation, appended ones extend them; moved ones
    // invalidate them only if boundaries_move_particles.
    void stage_boundaries() {
        if (!boundaries) return;
        timed(Stage::boundaries, [&] { boundaries(parts); });
        if (boundaries_move_particles) rebuild_next = true;
    }

    // Bring h, rho, p, c up to date with the positions (before output, or the first step).
    void prepare() {
        stage_neighbours();
        stage_density();
    }
};

}  // namespace rsph
