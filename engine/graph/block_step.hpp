#pragma once
// One time step as a dataflow over blocks of consecutive (spatially sorted) particles, the
// alternative to StepGraph's barrier after every stage:
//
//   neighbours -> [density(k) -> pairs(k)] -> timestep, gradients -> [pair_forces(k) -> integrate(k)] -> boundaries
//
// pairs(k) (signal speeds, extras) starts once density is done for every block that k's lists
// reach; integrate(k) once pair forces are done for every block whose lists reach k or that k's
// lists reach (they read k's positions). The time step is a global minimum and stays a barrier.
// Blocks whose density needs a re-query (stages/density.hpp) and those depending on them finish
// after the dataflow. Every per-particle result is the one the per-stage graph computes (tested).
//
// With ghosts whose state follows the fluid (walls, outlets) the pairs wait for every block's
// density: a ghost's state reads the fluid of every block its list reaches, and any block may
// read the ghost.
//
// Stage timers: "density" covers density and pairs, "pair_forces" covers pair forces and
// integration (they overlap).
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/parallel.hpp"
#include "graph/block_dataflow.hpp"
#include "graph/step_context.hpp"

namespace rsph {

namespace detail {

// The blocks that the candidate lists of block k reach (ascending, k included).
template <class Context>
std::vector<std::uint32_t> reached_blocks(const Context& ctx, std::size_t k) {
    const std::size_t B = ctx.pair_block, n = ctx.parts.size();
    std::vector<std::uint32_t> out{static_cast<std::uint32_t>(k)};
    for (std::size_t i = k * B; i < std::min(n, (k + 1) * B); ++i) {
        std::size_t end = 0;  // lists ascend: divide only when an entry leaves the current block
        for (const std::uint32_t j : ctx.candidates.list[i]) {
            if (j < end) continue;
            const std::size_t b = j / B;
            end = (b + 1) * B;
            out.push_back(static_cast<std::uint32_t>(b));
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace detail

template <class Context>
void run_block_step(Context& ctx) {
    constexpr int D = Context::dimension;
    using Kernel = typename Context::kernel;
    auto& parts = ctx.parts;
    const std::size_t n = parts.size(), B = ctx.pair_block, blocks = (n + B - 1) / B;
    auto first = [&](std::size_t k) { return k * B; };
    auto last = [&](std::size_t k) { return std::min(n, (k + 1) * B); };

    std::vector<std::vector<std::uint32_t>> deps(blocks);
    reset_signal_speeds(parts, ctx.vsig);
    SignalSpeedVisitor<D> visit{ArrayPartners<D>{parts}, ctx.vsig};
    InteractionsFound found;
    auto pairs_of = [&](std::size_t k) {
        found.counted.local() +=
            interactions_range<D, Kernel>(parts, ctx.box, ctx.candidates, first(k), last(k), visit, found.extras.local());
    };

    if (!ctx.prepared) {
        ctx.stage_neighbours();
        ctx.timed(Stage::density, [&] {
            SummationDensity<D, Kernel> density(parts, ctx.box, ctx.tree, ctx.candidates, ctx.density, ctx.eos, ctx.dt);
            const auto left = run_block_dataflow(
                blocks, deps,
                [&](std::size_t k) {
                    const bool ok = density.solve_range(first(k), last(k));
                    deps[k] = detail::reached_blocks(ctx, k);
                    return ok && !ctx.has_ghost_states();  // else every block's pairs wait (below)
                },
                pairs_of);
            ctx.record_density(density.finish());
            if (ctx.has_ghost_states()) ctx.update_ghost_states();
            parallel_for(left.size(), [&](std::size_t q) {
                deps[left[q]] = detail::reached_blocks(ctx, left[q]);  // lists re-queried since
                pairs_of(left[q]);
            });
        });
        ctx.prepared = true;
    } else {  // h, rho, p, c already up to date (after an output): only the pass over pairs
        ctx.timed(Stage::pairs, [&] {
            parallel_for(blocks, [&](std::size_t k) {
                deps[k] = detail::reached_blocks(ctx, k);
                pairs_of(k);
            });
        });
    }
    ctx.timed(Stage::pairs, [&] {
        ctx.neighbour_stats = found.insert(parts, ctx.box, ctx.candidates, visit);
        // an inserted extra (a, b) lets the lists of a's block reach b's block
        for (const auto& v : found.extras)
            for (const auto& [a, b] : v) {
                auto& d = deps[a / B];
                const auto blk = static_cast<std::uint32_t>(b / B);
                if (!std::binary_search(d.begin(), d.end(), blk)) d.insert(std::lower_bound(d.begin(), d.end(), blk), blk);
            }
        // integrate(k) overwrites k's positions: it waits for every block that reads them too
        std::vector<std::vector<std::uint32_t>> sym = deps;
        for (std::size_t k = 0; k < blocks; ++k)
            for (const std::uint32_t j : deps[k]) sym[j].push_back(static_cast<std::uint32_t>(k));
        for (auto& d : sym) {
            std::sort(d.begin(), d.end());
            d.erase(std::unique(d.begin(), d.end()), d.end());
        }
        deps.swap(sym);
    });
    ctx.stage_timestep();
    ctx.stage_gradients();

    ctx.timed(Stage::pair_forces, [&] {
        const PairForces<D, Kernel> forces(parts, ctx.box, ctx.candidates, ctx.scheme, ctx.dt, ctx.sample_epsilon(),
                                           ctx.body_acceleration, ctx.pair_work,
                                           ctx.uses_gradients() ? &ctx.gradients : nullptr);
        tbb::enumerable_thread_specific<typename PairForces<D, Kernel>::Scratch> scratch;
        run_block_dataflow(
            blocks, deps,
            [&](std::size_t k) {
                forces.run_block(first(k), last(k), scratch.local());
                return true;
            },
            [&](std::size_t k) { integrate_range(parts, ctx.box, ctx.dt, first(k), last(k), ctx.candidates.path_lengths()); });
    });
    ctx.finish_step();
    ctx.stage_boundaries();
}

}  // namespace rsph
