// The free jet's boundaries on the coarse preset: an ambient box with outlets and no jet stays at
// rest; the inlet injects rho v per column cross-section; ids stay unique; gas leaves through the
// outlets and never through the wall; a continued run is bitwise the uninterrupted one, and 1 and
// 2 threads give bitwise the same run.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <unistd.h>

#include <tbb/global_control.h>

#include "../unit/checkpoint_files.hpp"
#include "cases/free_jet_case.hpp"
#include "cases/free_jet_run.hpp"

namespace {

rsph::io::Params jet_params(const std::vector<std::string>& sets) {
    return rsph::io::load_params(std::string(RSPH_SOURCE_DIR) + "/cases/free_jet_small.yaml", sets,
                                 [](const std::string&, const std::string&) -> const rsph::io::Schema& {
                                     return rsph::free_jet_schema();
                                 });
}

// Bitwise the same particles, in the same order: ids, positions, velocities, energies, densities.
void check_same_particles(const rsph::Particles<3>& a, const rsph::Particles<3>& b) {
    CHECK(a.id == b.id);  // the new ids too
    CHECK(a.x == b.x);
    CHECK(a.v == b.v);
    CHECK(a.e == b.e);
    CHECK(a.rho == b.rho);
}

}  // namespace

TEST_CASE("free jet: a box of ambient air with outlets and no jet stays at rest") {
    for (const std::string scheme : {"scheme=rsph", "scheme=gsph", "scheme=sph"}) {
        CAPTURE(scheme);
        const auto r = rsph::run_free_jet(jet_params({scheme, "jet.on=false", "t_end=0.01"}), {});
        REQUIRE(r.failure.empty());
        double vmax = 0.0, dp = 0.0;
        for (std::size_t i = 0; i < r.final_state.size(); ++i) {
            if (r.final_state.kind[i] != rsph::ParticleKind::fluid) continue;
            vmax = std::max(vmax, r.final_state.v[i].norm());
            dp = std::max(dp, std::abs(r.final_state.p[i] - 101000.0));
        }
        MESSAGE(scheme << ": max |v| " << vmax << " m/s, max |p - p_a| " << dp << " Pa after " << r.steps << " steps");
        CHECK(vmax < 1e-9);
        CHECK(dp < 1e-6);
        CHECK(r.removed == 0);
        CHECK(r.injected == 0);
    }
}

TEST_CASE("free jet: with gravity the ambient is hydrostatic and stays nearly at rest") {
    const auto r = rsph::run_free_jet(jet_params({"scheme=rsph", "jet.on=false", "gravity=9.81", "t_end=0.02"}), {});
    REQUIRE(r.failure.empty());
    double vmax = 0.0;
    for (std::size_t i = 0; i < r.final_state.size(); ++i)
        if (r.final_state.kind[i] == rsph::ParticleKind::fluid) vmax = std::max(vmax, r.final_state.v[i].norm());
    MESSAGE("gravity 9.81: max |v| " << vmax << " m/s after " << r.time << " s");
    // the discrete pressure gradient balances g to ~1.4 %: 0.003 m/s after 0.02 s (measured)
    CHECK(vmax < 0.01);
    CHECK(r.setup.ambient_p_at(1000.0) == doctest::Approx(101000.0 * std::exp(-9.81 * 1000.0 / (287.0 * 273.0))));
}

TEST_CASE("free jet: inlet mass flux, unique ids, outflow and wall") {
    const auto params = jet_params({"scheme=gsph", "t_end=0.05"});
    const auto r = rsph::run_free_jet(params, {});
    REQUIRE(r.failure.empty());
    const auto& s = r.setup;
    // The nozzle's lattice columns: the exact inflow is rho v (columns dx^2); pi r^2 is 4.5 % larger here.
    int columns = 0;
    for (double x = -s.box_x / 2 + s.spacing / 2; x < s.box_x / 2; x += s.spacing)
        for (double y = -s.box_y / 2 + s.spacing / 2; y < s.box_y / 2; y += s.spacing)
            columns += x * x + y * y < s.nozzle_radius * s.nozzle_radius;
    const double dx = s.spacing, v = s.nozzle_speed, t = r.time;
    // a column's particle crosses z = 0 at t = (k + 1/2) dx / v
    const double crossings = columns * std::floor(t * v / dx + 0.5);
    CHECK(static_cast<double>(r.injected) == crossings);
    const double design = s.jet_rho() * v * std::numbers::pi * s.nozzle_radius * s.nozzle_radius;
    MESSAGE("inlet mass flux " << r.inlet_mass_flux << " kg/s, rho v pi r^2 = " << design << " kg/s");
    CHECK(r.inlet_mass_flux == doctest::Approx(design).epsilon(0.10));
    std::set<std::uint64_t> ids(r.final_state.id.begin(), r.final_state.id.end());
    CHECK(ids.size() == r.final_state.size());
    std::size_t below = 0, jet = 0;
    for (std::size_t i = 0; i < r.final_state.size(); ++i) {
        if (r.final_state.kind[i] != rsph::ParticleKind::fluid) continue;
        below += r.final_state.x[i][2] < 0.0;
        jet += r.final_state.origin[i] == 1;
    }
    CHECK(below == 0);
    CHECK(jet == r.injected);  // nothing of the jet has reached an outlet yet
    CHECK(r.front.back().front > 0.0);
}

TEST_CASE("free jet: a run continued from its checkpoint is bitwise the uninterrupted run") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("rsph_restart_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::vector<std::string> common{"checkpoint.interval=0.01", "output.interval=0.005"};
    auto with = [&](const char* t_end) {
        auto s = common;
        s.push_back(t_end);
        return jet_params(s);
    };
    rsph::FreeJetOptions first;
    first.out = dir / "continued";
    REQUIRE(rsph::run_free_jet(with("t_end=0.01"), first).failure.empty());  // stops at the checkpoint
    REQUIRE(fs::exists(dir / "continued" / "checkpoint.bin"));
    rsph::FreeJetOptions cont = first;
    cont.restart = dir / "continued";
    const auto a = rsph::run_free_jet(with("t_end=0.02"), cont);
    rsph::FreeJetOptions straight;
    straight.out = dir / "straight";
    const auto b = rsph::run_free_jet(with("t_end=0.02"), straight);
    REQUIRE(a.failure.empty());
    REQUIRE(b.failure.empty());
    CHECK(a.steps == b.steps);
    check_same_particles(a.final_state, b.final_state);
    CHECK(a.injected == b.injected);
    CHECK(a.removed == b.removed);
    CHECK(a.entered == b.entered);
    CHECK(a.not_refilled == b.not_refilled);
    CHECK(a.timers.neighbour_rebuilds == b.timers.neighbour_rebuilds);  // the straight run rebuilds at the checkpoint too
    REQUIRE(a.front.size() == b.front.size());
    for (std::size_t k = 0; k < a.front.size(); ++k) CHECK(a.front[k].front == b.front[k].front);
    // both folders hold the same snapshot series
    for (const char* f : {"snapshot_0004.h5", "jet_front.csv"}) CHECK(fs::exists(dir / "continued" / f));
    CHECK(rsph::test::same_run(dir / "straight", dir / "continued"));  // summary results included
    // a changed key other than t_end is refused
    rsph::FreeJetOptions bad = cont;
    CHECK_THROWS_AS(rsph::run_free_jet(jet_params({"checkpoint.interval=0.01", "output.interval=0.005", "t_end=0.03",
                                                   "cfl=0.2"}),
                                       bad),
                    rsph::io::ParamError);
    fs::remove_all(dir);
}

TEST_CASE("free jet: bitwise the same on 1 and 2 threads while particles enter") {
    const auto params = jet_params({"scheme=rsph", "t_end=0.02"});
    rsph::FreeJetResult one, two;
    {
        tbb::global_control g(tbb::global_control::max_allowed_parallelism, 1);
        one = rsph::run_free_jet(params, {});
    }
    {
        tbb::global_control g(tbb::global_control::max_allowed_parallelism, 2);
        two = rsph::run_free_jet(params, {});
    }
    REQUIRE(one.failure.empty());
    REQUIRE(two.failure.empty());
    MESSAGE("injected " << one.injected << ", removed " << one.removed << " in " << one.steps << " steps");
    CHECK(one.injected > 0);
    CHECK(one.steps == two.steps);
    CHECK(one.injected == two.injected);
    CHECK(one.removed == two.removed);
    check_same_particles(one.final_state, two.final_state);
    CHECK(one.final_state.h == two.final_state.h);
}

TEST_CASE("free jet: lists extended in place for appended particles give bitwise the run with fresh lists") {
    // The inlet appends particles (and the outlets, later in the run); the kept lists take them in
    // without a rebuild (neighbours/candidates.hpp), and the run is the one with every list
    // queried afresh every step.
    const auto params = jet_params({"scheme=rsph", "t_end=0.02"});
    rsph::FreeJetOptions fresh_lists;
    fresh_lists.reuse_neighbours = false;
    const auto kept = rsph::run_free_jet(params, {});
    const auto fresh = rsph::run_free_jet(params, fresh_lists);
    REQUIRE(kept.failure.empty());
    REQUIRE(fresh.failure.empty());
    MESSAGE("injected " << kept.injected << ", entered " << kept.entered << " in " << kept.steps << " steps; "
                        << kept.timers.neighbour_rebuilds << " rebuilds");
    CHECK(kept.injected > 0);
    CHECK(fresh.timers.neighbour_rebuilds == fresh.timers.calls[static_cast<int>(rsph::Stage::neighbours)]);
    CHECK(kept.timers.neighbour_rebuilds * 4 < kept.steps);
    CHECK(kept.steps == fresh.steps);
    CHECK(kept.injected == fresh.injected);
    CHECK(kept.entered == fresh.entered);
    CHECK(kept.not_refilled == fresh.not_refilled);
    CHECK(kept.removed == fresh.removed);
    check_same_particles(kept.final_state, fresh.final_state);
    CHECK(kept.final_state.h == fresh.final_state.h);
}
