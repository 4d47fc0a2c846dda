// Micro-benchmarks of the step's stages (Google Benchmark) on generated 3D periodic boxes of
// ~10^4, 10^5 and 10^6 particles (jittered lattice at uniform density, or a Sod-like density
// jump), and full runs of the six Table 1 cases. Counters: items/s = particles/s for per-particle
// stages, interactions/s (partner entries, 2 per pair) for the pair stages, steps/s for Table 1.
//
//   build/bench/rsph_bench                                  all of it (the 10^6 cases take minutes)
//   build/bench/rsph_bench --benchmark_filter='/22/'        the 10^4 boxes only
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "cases/lattice_box.hpp"
#include "cases/scheme_keys.hpp"
#include "cases/shock_tube_case.hpp"
#include "cases/shock_tube_run.hpp"
#include "graph/step_graph.hpp"
#include "io/params.hpp"

namespace {

using namespace rsph;

// args: side (22, 46, 100 -> 1.06e4, 9.7e4, 1e6 particles), density jump (0/1)
StepContext<3> box_3d(const benchmark::State& st, SchemeKind kind = SchemeKind::rsph, int order = 1) {
    auto ctx = make_context<3>(shared_params({"scheme=" + std::string(to_string(kind)), "gsph.order=" + std::to_string(order)}));
    LatticeBox b;
    b.n = static_cast<int>(st.range(0));
    b.density_jump = st.range(1) != 0;
    make_lattice_box<3>(b, ctx);
    ctx.dt_limit = 1e30;
    ctx.prepare();
    ctx.stage_pairs();
    ctx.stage_timestep();
    ctx.stage_gradients();
    return ctx;
}

std::int64_t particles(const StepContext<3>& c) { return static_cast<std::int64_t>(c.parts.size()); }
std::int64_t interactions(const StepContext<3>& c) { return static_cast<std::int64_t>(c.neighbour_stats.interactions); }

void BM_kdtree_build(benchmark::State& st) {
    auto ctx = box_3d(st);
    for (auto _ : st) ctx.tree.build(ctx.parts.x, ctx.box);
    st.SetItemsProcessed(st.iterations() * particles(ctx));
}

void BM_neighbour_query(benchmark::State& st) {  // tree build + candidate query; items = candidates found
    auto ctx = box_3d(st);
    std::int64_t found = 0;
    for (auto _ : st) {
        ctx.stage_neighbours();
        found = 0;
        for (const auto& l : ctx.candidates.list) found += static_cast<std::int64_t>(l.size());
    }
    st.SetItemsProcessed(st.iterations() * found);
}

// The neighbour stage while particles are appended (an inlet, outlets): each iteration appends
// range(2) particles at random places of the still box, then runs the neighbour stage, which
// extends the kept lists in place (range(3) = 1; a rebuild once the appended ones exceed 5 %) or
// rebuilds every list (range(3) = 0, the cost of an append without in-place extension). items = stages.
void BM_neighbours_appending(benchmark::State& st) {
    auto ctx = box_3d(st);
    ctx.sort_interval = 0;  // isolate the appends (the jet sorts every 16 steps)
    ctx.reuse_neighbours = st.range(3) != 0;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const std::uint64_t rebuilds_before = ctx.timers.neighbour_rebuilds;
    for (auto _ : st) {
        st.PauseTiming();
        for (std::int64_t k = 0; k < st.range(2); ++k) {
            Vec<3> x;
            for (int j = 0; j < 3; ++j) x[j] = ctx.box.lo[j] + u01(rng) * (ctx.box.hi[j] - ctx.box.lo[j]);
            const auto& p = ctx.parts;
            ctx.parts.append(x, Vec<3>::Zero(), p.m[0], p.rho[0], p.p[0], p.e[0], p.h[0], p.size(), ParticleKind::fluid);
        }
        st.ResumeTiming();
        ctx.stage_neighbours();
    }
    st.SetItemsProcessed(st.iterations());
    st.counters["rebuilds"] = static_cast<double>(ctx.timers.neighbour_rebuilds - rebuilds_before);
    st.counters["appended"] = static_cast<double>(st.iterations() * st.range(2));
}

void BM_density(benchmark::State& st) {  // summation density with the h iteration, from a fresh query
    auto ctx = box_3d(st);
    for (auto _ : st) {
        st.PauseTiming();
        ctx.stage_neighbours();
        st.ResumeTiming();
        ctx.stage_density();
    }
    st.SetItemsProcessed(st.iterations() * particles(ctx));
}

void BM_interaction_lists(benchmark::State& st) {
    auto ctx = box_3d(st);
    for (auto _ : st) {
        st.PauseTiming();
        ctx.stage_neighbours();
        ctx.stage_density();
        st.ResumeTiming();
        ctx.stage_pairs();
    }
    st.SetItemsProcessed(st.iterations() * interactions(ctx));
}

template <SchemeKind K, int Order>
void BM_pair_forces(benchmark::State& st) {
    auto ctx = box_3d(st, K, Order);
    for (auto _ : st) ctx.stage_pair_forces();
    st.SetItemsProcessed(st.iterations() * interactions(ctx));
}

void BM_integrate(benchmark::State& st) {
    auto ctx = box_3d(st);
    ctx.stage_pair_forces();
    ctx.dt = 0.0;  // a zero step keeps the box as it is
    for (auto _ : st) integrate(ctx.parts, ctx.box, ctx.dt);
    st.SetItemsProcessed(st.iterations() * particles(ctx));
}

template <SchemeKind K, int Order>
void BM_step(benchmark::State& st) {
    auto ctx = box_3d(st, K, Order);
    StepGraph<StepContext<3>> graph(ctx);
    ctx.dt_limit = 1e30;
    graph.run_step();  // box_3d left the state prepared; from here on every step is a full one
    for (auto _ : st) {
        ctx.dt_limit = 1e30;
        graph.run_step();
    }
    st.SetItemsProcessed(st.iterations() * particles(ctx));  // particle-updates/s
    st.counters["neighbours"] = static_cast<double>(interactions(ctx)) / static_cast<double>(particles(ctx));
}

void BM_table1(benchmark::State& st) {  // a whole run of Table 1 case N with RSPH, no output
    const std::string file = std::string(RSPH_SOURCE_DIR) + "/cases/shock_tube_test" + std::to_string(st.range(0)) + ".yaml";
    const auto params = io::load_params(file, {}, [](const std::string&, const std::string&) -> const io::Schema& {
        return shock_tube_schema();
    });
    std::uint64_t steps = 0;
    for (auto _ : st) steps += run_shock_tube(params, ShockTubeOptions{}).steps;
    st.SetItemsProcessed(static_cast<std::int64_t>(steps));  // steps/s
}

void sizes(benchmark::internal::Benchmark* b) {
    for (long side : {22, 46, 100})
        for (long jump : {0, 1}) b->Args({side, jump});
    b->ArgNames({"side", "jump"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_kdtree_build)->Apply(sizes);
BENCHMARK(BM_neighbour_query)->Apply(sizes);
BENCHMARK(BM_neighbours_appending)
    ->ArgsProduct({{46}, {0}, {10, 100}, {0, 1}})
    ->ArgNames({"side", "jump", "appended", "kept"})
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_density)->Apply(sizes);
BENCHMARK(BM_interaction_lists)->Apply(sizes);
BENCHMARK(BM_pair_forces<SchemeKind::sph, 1>)->Apply(sizes);
BENCHMARK(BM_pair_forces<SchemeKind::gsph, 1>)->Apply(sizes);
BENCHMARK(BM_pair_forces<SchemeKind::gsph, 2>)->Apply(sizes);
BENCHMARK(BM_pair_forces<SchemeKind::rsph, 1>)->Apply(sizes);
BENCHMARK(BM_integrate)->Apply(sizes);
BENCHMARK(BM_step<SchemeKind::sph, 1>)->Apply(sizes);
BENCHMARK(BM_step<SchemeKind::gsph, 1>)->Apply(sizes);
BENCHMARK(BM_step<SchemeKind::gsph, 2>)->Apply(sizes);
BENCHMARK(BM_step<SchemeKind::rsph, 1>)->Apply(sizes);
BENCHMARK(BM_table1)->DenseRange(1, 6)->ArgName("test")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
