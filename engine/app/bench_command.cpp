#include "app/bench_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "cases/lattice_box.hpp"
#include "cases/scheme_keys.hpp"
#include "core/activity.hpp"
#include "distributed/comm.hpp"
#include "distributed/domain.hpp"
#include "distributed/snapshot_share.hpp"
#include "graph/step_graph.hpp"
#include "io/limits.hpp"

namespace rsph::app {

namespace {

double peak_rss_bytes() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return static_cast<double>(ru.ru_maxrss) * 1024.0;  // Linux reports KiB
}

template <int D, class Kernel>
int bench_dim(const BenchOptions& opt) {
    std::vector<std::string> sets{"kernel=" + opt.kernel};
    if (opt.scheme == "sph" || opt.scheme == "gsph" || opt.scheme == "rsph") {
        sets.push_back("scheme=" + opt.scheme);
    } else if (opt.scheme == "gsph2") {
        sets.insert(sets.end(), {"scheme=gsph", "gsph.order=2"});
    } else {
        throw io::ParamError("--scheme: unknown scheme '" + opt.scheme + "' (sph, gsph, gsph2, rsph)");
    }
    // the case keys' defaults, as in a run (cases/scheme_keys.hpp)
    auto ctx = make_context<D, Kernel>(shared_params(sets));
    if (opt.pair_block > 0) ctx.pair_block = static_cast<std::size_t>(opt.pair_block);
    // The lattice counted in doubles and checked against the machine before it is allocated.
    const double side = std::max(2.0, std::round(std::pow(static_cast<double>(opt.n), 1.0 / D)));
    const double particles = std::pow(side, D);
    if (particles > io::max_indexable_particles)
        throw io::ParamError("--n " + io::count_text(static_cast<double>(opt.n)) + ": " + io::count_text(particles) +
                             " particles, more than the " + io::number_text(io::max_indexable_particles) +
                             " a run can index (32-bit neighbour lists)");
    const double need = io::memory_bytes(D, ctx.density.h_factor * Kernel::support_factor / 3.0, particles), have = io::physical_memory_bytes();
    if (have > 0.0 && need > have)
        throw io::ParamError("--n " + io::count_text(static_cast<double>(opt.n)) + ": " + io::count_text(particles) +
                             " particles need about " + io::bytes_text(need) + " of memory, more than the " +
                             io::bytes_text(have) + " this machine has");
    LatticeBox box;
    box.n = static_cast<int>(side);
    box.density_jump = opt.density_jump;
    activity::set("setting up the bench box (" + io::count_text(particles) + " particles)");
    make_lattice_box<D>(box, ctx);
    // Under mpirun: every rank laid out the box and keeps its share (driver/case_driver.hpp).
    const Comm& comm = Comm::world();
    std::optional<Domain<D>> domain;
    if (comm.distributed()) {
        domain.emplace(comm, ctx.box);
        domain->distribute(ctx.parts);
        ctx.domain = &*domain;
        ctx.prepared = false;
    }

    StepGraph<StepContext<D, Kernel>> graph(ctx);
    ctx.dt_limit = 1e30;
    graph.run_step();  // warm-up: first tree, allocations
    ctx.timers = {};
    ctx.density_total = {};
    const DomainStats before = domain ? domain->stats() : DomainStats{};
    const std::size_t rebuilds_before = ctx.timers.neighbour_rebuilds;
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < opt.steps; ++s) {
        ctx.dt_limit = 1e30;
        graph.run_step();
    }
    const double wall = comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    // the state the steps reached, for comparing builds and rank counts (not timed)
    if (!opt.snapshot.empty()) write_particle_snapshot(ctx, opt.snapshot, std::string(to_string(ctx.scheme.kind)), io::UnitSystem{});
    // where distributed: this rank's own particles (the interactions are theirs), and all ranks'
    const double local = static_cast<double>(domain ? domain->own_count() : ctx.parts.size());
    const double n = domain ? static_cast<double>(domain->global_count()) : local;
    const double neighbours = static_cast<double>(ctx.neighbour_stats.interactions) / local;
    const double ups = n * opt.steps / wall;
    const int cores = opt.threads * comm.size();
    nlohmann::json j;
    j["dim"] = D;
    j["scheme"] = opt.scheme;
    j["kernel"] = opt.kernel;
    j["h_factor"] = ctx.density.h_factor;
    j["density_jump"] = opt.density_jump;
    j["particles"] = static_cast<std::size_t>(n);
    j["ranks"] = comm.size();
    j["mean_neighbours"] = neighbours;
    j["steps"] = opt.steps;
    j["threads"] = opt.threads;
    j["pair_block"] = ctx.pair_block;
    j["wall_seconds_per_step"] = wall / opt.steps;
    j["particle_updates_per_second"] = ups;
    j["neighbour_interactions_per_second_per_core"] = ups * neighbours / cores;
    if (domain) {
        // rank 0's: its halo copies per own particle, and its seconds in exchanges, refreshes,
        // sorts, reductions and the waits in them
        const DomainStats& d = domain->stats();
        j["halo_fraction"] = domain->halo_fraction_now();
        j["exchange_seconds_per_step"] = (d.exchange_seconds - before.exchange_seconds) / opt.steps;
        j["halo_exchanges"] = d.exchanges - before.exchanges;
        j["sorts"] = d.sorts - before.sorts;
    }
    // Steps whose neighbour stage queried every particle (the others kept the lists, see
    // neighbours/candidates.hpp), and particles re-queried alone in the density stage.
    j["neighbour_rebuilds"] = ctx.timers.neighbour_rebuilds - rebuilds_before;
    j["requeried_per_step"] = static_cast<double>(ctx.density_total.requeried) / opt.steps;
    j["density_sums_per_particle_step"] = static_cast<double>(ctx.density_total.evaluations) / (n * opt.steps);
    j["peak_rss_bytes"] = peak_rss_bytes();
    j["peak_rss_bytes_per_particle"] = peak_rss_bytes() / n;
    nlohmann::json stages;
    for (int s = 0; s < static_cast<int>(Stage::count); ++s)
        stages[stage_name(static_cast<Stage>(s))] = ctx.timers.seconds[s] / opt.steps;
    j["stage_seconds_per_step"] = stages;
    std::printf("%s\n", j.dump().c_str());
    return 0;
}

}  // namespace

template <int D>
int bench_kernel(const BenchOptions& opt) {
    const auto kind = parse_kernel_kind(opt.kernel);
    if (!kind) throw io::ParamError("--kernel: unknown kernel '" + opt.kernel + "'");
    return with_kernel<D>(*kind, [&]<class Kernel>() { return bench_dim<D, Kernel>(opt); });
}

int bench_command(const BenchOptions& opt) {
    switch (opt.dim) {
        case 1: return bench_kernel<1>(opt);
        case 2: return bench_kernel<2>(opt);
        case 3: return bench_kernel<3>(opt);
    }
    throw std::invalid_argument("--dim must be 1, 2 or 3");
}

}  // namespace rsph::app
