#pragma once
// The bodies of the step's stages (graph/step_context.hpp), included only where they are compiled:
// once per dimension and kernel (graph/step_instance.cpp.in, engine/CMakeLists.txt), so that a
// case, a test or a benchmark that runs a step does not compile them again.
#include "graph/step_context.hpp"

namespace rsph {

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_neighbours() {
    timed(Stage::neighbours, [&] {
        const bool sort_now = sort_interval && step % sort_interval == 0;
        if (domain) {
            // The same sort over every rank's particles, then new halo copies; between sorts the
            // copies take their owners' state while they still cover the reach.
            const auto support = [](double h) { return Kernel::support(h); };
            if (sort_now || !domain->keep_halo(parts, candidates, support)) {
                domain->drop_halo(parts);
                if (sort_now) {
                    const auto [hsum, n] = domain->h_sum(parts);
                    domain->sort(parts, 0.25 * Kernel::support(hsum / static_cast<double>(std::max<std::size_t>(1, n))));
                }
                domain->exchange_halo(parts, support);
            }
        } else if (sort_now) {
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

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_density() {
    while (true) {
        if (domain) domain->save(parts);
        timed(Stage::density, [&] {
            record_density(summation_density<D, Kernel>(parts, box, tree, candidates, density, eos(), dt,
                                                         domain ? domain->halo_mask() : nullptr));
        });
        if (!domain || domain->complete_after_density(parts, candidates, [](double h) { return Kernel::support(h); })) {
            if (domain) {
                // The halo copies were not solved, but their lists must cover their new h as a
                // solved particle's do: the pairs stage finds a partner's extras from its side.
                const std::uint8_t* halo = domain->halo_mask();
                parallel_for(parts.size(), [&](std::size_t b) {
                    if (halo[b] && Kernel::support(parts.h[b]) > candidates.guaranteed(b))
                        requery(tree, parts.x, b, Kernel::support(parts.h[b]) * density.search_margin, candidates);
                });
            }
            stage_ghost_states();  // from the fluid's new state, the halo copies' included
            if (domain && has_ghost_states()) domain->refresh(parts);
            break;
        }
        // The halo fell short of what the stage read: undo it and redo it with a wider one.
        domain->restore(parts);
        domain->widen();
        timed(Stage::neighbours, [&] {
            domain->drop_halo(parts);
            domain->exchange_halo(parts, [](double h) { return Kernel::support(h); });
            tree.build(parts.x, box);
            query_candidates<D, Kernel>(tree, parts, density.search_margin, candidates);
            ++timers.neighbour_rebuilds;
        });
    }
    prepared = true;
}

template <int D, class Kernel>
void StepContext<D, Kernel>::share_prepared_state() {
    if (!domain || !prepared) return;
    timed(Stage::neighbours, [&] {
        domain->exchange_halo(parts, [](double h) { return Kernel::support(h); });
        tree.build(parts.x, box);
        query_candidates<D, Kernel>(tree, parts, density.search_margin, candidates);
        ++timers.neighbour_rebuilds;
        rebuild_next = false;
    });
}

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_pairs() {
    timed(Stage::pairs, [&] {
        pack_partner_states<D, Kernel>(parts, scheme, pair_work.partners);
        pair_work.current = true;
        neighbour_stats = signal_speeds_and_extras<D, Kernel>(parts, pair_work.partners.data(), box, candidates, vsig,
                                                              domain ? domain->halo_mask() : nullptr);
    });
}

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_timestep() {
    timed(Stage::timestep, [&] { dt = std::min(cfl_time_step(parts, vsig, cfl), dt_limit); });
}

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_gradients() {
    if (!uses_gradients()) return;
    timed(Stage::gradients, [&] {
        primitive_gradients<D, Kernel>(parts, box, candidates, gradients, scheme.gradient_scale);
        if (domain) domain->refresh_gradients(gradients);  // the pair forces read the partners'
    });
}

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_pair_forces() {
    if (domain) dt = domain->min(dt);  // here, not in the timestep stage: the gradients' exchange may run beside it
    timed(Stage::pair_forces, [&] { pair_forces<D, Kernel>(parts, box, candidates, scheme, dt, sample_epsilon(), body_acceleration, pair_work,
                                                              uses_gradients() ? &gradients : nullptr, pair_block,
                                                              domain ? domain->halo_mask() : nullptr); });
}

template <int D, class Kernel>
void StepContext<D, Kernel>::stage_integrate() {
    // halo copies stay put: their forces lacked partners, and they take their owners' state next
    timed(Stage::integrate, [&] { integrate(parts, box, dt, candidates.path_lengths(), domain ? domain->halo_mask() : nullptr); });
    finish_step();
}

}  // namespace rsph
