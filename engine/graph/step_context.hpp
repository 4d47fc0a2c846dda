#pragma once
// Everything one time step reads and writes, and the stages that the task graph runs. Each stage
// is a thin call into stages/ or neighbours/; it only reads and writes the arrays named in its
// comment. The heavy stage bodies are in graph/step_stages.hpp, compiled once per dimension and
// kernel (the explicit instantiations at the end of this file).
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
#include "distributed/domain.hpp"
#include "kernels/kernel_table.hpp"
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

    // configuration: the physics from the case's keys (make_context(), cases/scheme_keys.hpp,
    // the one place their defaults live); the rest are engine settings that change the work only
    Box<D> box;
    SchemeConfig scheme;
    DensityParams density;
    double cfl = unset_parameter;
    std::uint64_t sort_interval = 16;  // steps between spatial sorts (0: never)
    // Keep the neighbour candidates over steps while their skin covers the motion (see
    // neighbours/candidates.hpp); false: query them afresh every step. Same results either way.
    bool reuse_neighbours = true;
    double rebuild_fraction = 0.05;  // rebuild all lists when more than this fraction was re-queried or is fast
    double max_widening = 4.0;       // rebuild when a particle moved more than this many skins since the build
    std::size_t pair_block = pair_block_size;  // particles per block of the pair-once evaluation
    Vec<D> body_acceleration = Vec<D>::Zero();  // gravity on the fluid
    // The boundary layer, which the case owns (boundary/ holds the types it composes). Stages
    // know only fluid particles, which evolve, and ghosts, whose state and motion (vhalf) the
    // layer sets: ghost_states after every density stage (walls mirror the fluid, outlets hold
    // the ambient pressure), reading the fluid and the candidate lists; boundaries after each
    // step (inflow, exchanges with outlets, reflection at walls), which may add and remove
    // particles (which Particles::generation tracks).
    std::function<void(Particles<D>&, const NeighbourCandidates&)> ghost_states;
    bool has_ghost_states() const { return static_cast<bool>(ghost_states); }
    IdealGas eos() const { return IdealGas{scheme.gamma}; }
    std::function<void(Particles<D>&)> boundaries;
    // The decomposition of a distributed run (distributed/domain.hpp); null on one rank. The
    // stages then work on this rank's particles and its halo copies.
    Domain<D>* domain = nullptr;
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
    void stage_neighbours();
    // reads x, m, e, dt (the last step's), candidates; writes h, dhdt, rho, p, c
    void stage_density();
    // reads x, h, rho, p, e, v of the fluid, candidates; writes the ghosts' state (the case's ghost_states)
    void stage_ghost_states() {
        if (!has_ghost_states()) return;
        timed(Stage::boundaries, [&] { update_ghost_states(); });
    }
    // For a boundary layer whose passes read an earlier pass's results on neighbouring ghosts
    // (boundary/outlet_buffer.hpp's layers): the halo copies take their owners' states.
    void share_states() {
        if (domain) domain->refresh(parts);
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
    void stage_pairs();
    // reads h, vsig; writes dt
    void stage_timestep();
    bool uses_gradients() const { return scheme.kind == SchemeKind::gsph && scheme.gsph.order == 2; }
    // reads x, v, m, rho, p, lists; writes gradients (GSPH order 2 only)
    void stage_gradients();
    // One epsilon per step (Sec. 3.2), a pure function of the step number so restarts repeat it.
    double sample_epsilon() const {
        return riemann::sample_epsilon(scheme.rsph.sequence, step + 1, scheme.rsph.seed, scheme.rsph.sample_range);
    }
    // reads the partner records (pair_work, packed by the pairs stage; else packed here), m, v,
    // kind, gradients, lists, dt; writes a, vhalf, dedt
    void stage_pair_forces();
    // reads vhalf, a, dedt, dhdt; writes x, v, e, h, candidates.moved
    void stage_integrate();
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
        timed(Stage::boundaries, [&] {
            if (domain)
                domain->apply_globally(parts, boundaries);
            else
                boundaries(parts);
        });
        if (boundaries_move_particles) rebuild_next = true;
    }

    // Just distributed over the ranks (driver/case_driver.hpp) in a prepared state (a case that
    // balanced its state after a density stage): the halo copies and lists the next step reads,
    // leaving every state as it is, as one process leaves it.
    void share_prepared_state();

    // Bring h, rho, p, c up to date with the positions (before output, or the first step).
    void prepare() {
        stage_neighbours();
        stage_density();
    }
};

// Compiled in graph/step_instance.cpp.in for every dimension and every kernel of the table.
#define RSPH_EXTERN_STEP_CONTEXT(K) \
    extern template struct StepContext<1, K<1>>; \
    extern template struct StepContext<2, K<2>>; \
    extern template struct StepContext<3, K<3>>;
RSPH_FOR_EACH_KERNEL(RSPH_EXTERN_STEP_CONTEXT)
#undef RSPH_EXTERN_STEP_CONTEXT

}  // namespace rsph
