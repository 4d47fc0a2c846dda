// Micro-benchmarks of the step's stages: a 3D perturbed lattice at uniform density (10^4
// particles by default) and the 1D Test 1 tube. Items/s counters: particles or pairs per second.
#include <benchmark/benchmark.h>

#include <random>

#include "cases/shock_tube.hpp"
#include "graph/step_context.hpp"
#include "graph/step_graph.hpp"

namespace {

using namespace rsph;

// n^3 particles on a unit-spacing lattice, jittered by 10% of the spacing, in a periodic box.
StepContext<3> lattice_3d(int n, SchemeKind kind, int order = 1) {
    StepContext<3> ctx;
    ctx.box.lo.setZero();
    ctx.box.hi = Vec<3>::Constant(n);
    ctx.box.periodic = {true, true, true};
    ctx.scheme.kind = kind;
    ctx.scheme.gsph.order = order;
    ctx.scheme.integrator = kind == SchemeKind::sph ? Integrator::euler : Integrator::time_centred;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    std::uint64_t id = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                Vec<3> x(i + 0.5 + jitter(rng), j + 0.5 + jitter(rng), k + 0.5 + jitter(rng));
                ctx.parts.append(x, Vec<3>(jitter(rng), jitter(rng), jitter(rng)), 1.0, 1.0, 1.0, 2.5,
                                 ctx.density.h_factor, id++, ParticleKind::fluid);
            }
    ctx.dt_limit = 1e30;
    ctx.prepare();
    ctx.stage_pairs();
    ctx.stage_timestep();
    return ctx;
}

void BM_neighbours_3d(benchmark::State& st) {
    auto ctx = lattice_3d(static_cast<int>(st.range(0)), SchemeKind::rsph);
    for (auto _ : st) ctx.stage_neighbours();
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(ctx.parts.size()));
}

void BM_density_3d(benchmark::State& st) {
    auto ctx = lattice_3d(static_cast<int>(st.range(0)), SchemeKind::rsph);
    for (auto _ : st) ctx.stage_density();
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(ctx.parts.size()));
}

void BM_pair_flux_3d(benchmark::State& st) {
    const auto kind = static_cast<SchemeKind>(st.range(1));
    const int order = static_cast<int>(st.range(2));
    auto ctx = lattice_3d(static_cast<int>(st.range(0)), kind, order);
    ctx.stage_gradients();
    for (auto _ : st) ctx.stage_pair_forces();
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(ctx.neighbour_stats.interactions));
    st.SetLabel(std::string(to_string(kind)) + (order == 2 ? "2" : ""));
}

void BM_step_3d(benchmark::State& st) {
    auto ctx = lattice_3d(static_cast<int>(st.range(0)), static_cast<SchemeKind>(st.range(1)));
    StepGraph<StepContext<3>> graph(ctx);
    for (auto _ : st) {
        ctx.dt_limit = 1e30;
        graph.run_step();
    }
    st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(ctx.parts.size()));
}

void BM_step_test1(benchmark::State& st) {
    StepContext<1> ctx;
    ShockTubeSetup s;
    s.left = {1.0, 0.0, 1.0};
    s.right = {0.25, 0.0, 0.1795};
    s.x_min = -0.4;
    s.x_max = 0.4;
    s.mass = 0.003;
    ctx.parts = make_shock_tube(s, GaussianKernel<1>::support_factor, ctx.box);
    StepGraph<StepContext<1>> graph(ctx);
    for (auto _ : st) {
        ctx.dt_limit = 1e-4;
        graph.run_step();
    }
    st.SetItemsProcessed(st.iterations());  // steps/s
}

const auto sph = static_cast<long>(SchemeKind::sph), gsph = static_cast<long>(SchemeKind::gsph),
           rsph_ = static_cast<long>(SchemeKind::rsph);

BENCHMARK(BM_neighbours_3d)->Arg(22)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_density_3d)->Arg(22)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_pair_flux_3d)
    ->Args({22, sph, 1})->Args({22, gsph, 1})->Args({22, gsph, 2})->Args({22, rsph_, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_step_3d)->Args({22, rsph_})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_step_test1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
