// A shock tube continued from its checkpoint (rsph run --restart) is bitwise the run that never
// stopped: particles, snapshot series, L1 errors, the conserved totals of t = 0 and the stage
// counters of the whole run (bench/compare_snapshots.py finds the folders the same); a changed key
// other than t_end is refused. A checkpoint written by another build is continued with a note.
#include <doctest/doctest.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "../unit/checkpoint_files.hpp"
#include "io/build_id.hpp"
#include "io/params.hpp"
#include "run_case.hpp"

TEST_CASE("shock tube: a run continued from its checkpoint is bitwise the uninterrupted run") {
    namespace fs = std::filesystem;
    using rsph::test::case_params;
    const fs::path dir = fs::temp_directory_path() / ("rsph_tube_restart_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    for (const char* scheme : {"scheme=rsph", "scheme=sph"}) {
        CAPTURE(scheme);
        const std::vector<std::string> common{scheme, "checkpoint.interval=0.05", "output.interval=0.025"};
        auto with = [&](const char* t_end) {
            auto s = common;
            s.push_back(t_end);
            return case_params("shock_tube_test1.yaml", s);
        };
        rsph::ShockTubeOptions first;
        first.out = dir / "continued";
        REQUIRE(rsph::run_shock_tube(with("t_end=0.1"), first).failure.empty());  // stops at a checkpoint
        REQUIRE(fs::exists(dir / "continued" / "checkpoint.bin"));
        rsph::ShockTubeOptions cont = first;
        cont.restart = dir / "continued";
        const auto a = rsph::run_shock_tube(with("t_end=0.2"), cont);
        rsph::ShockTubeOptions straight;
        straight.out = dir / "straight";
        const auto b = rsph::run_shock_tube(with("t_end=0.2"), straight);
        REQUIRE(a.failure.empty());
        REQUIRE(b.failure.empty());
        CHECK(a.steps == b.steps);
        CHECK(a.final_state.x == b.final_state.x);
        CHECK(a.final_state.v == b.final_state.v);
        CHECK(a.final_state.e == b.final_state.e);
        CHECK(a.final_state.rho == b.final_state.rho);
        CHECK(a.final_state.h == b.final_state.h);
        CHECK(a.l1.rho == b.l1.rho);
        CHECK(a.start.energy == b.start.energy);
        CHECK(a.end.energy == b.end.energy);
        // the counters cover the whole run and equal the straight run's: the stages, the
        // neighbour rebuilds (the straight run rebuilds where a continued one must, at the
        // checkpoint) and the density stage's re-queries
        for (int s = 0; s < static_cast<int>(rsph::Stage::count); ++s) CHECK(a.timers.calls[s] == b.timers.calls[s]);
        CHECK(a.timers.neighbour_rebuilds == b.timers.neighbour_rebuilds);
        CHECK(a.density.requeried == b.density.requeried);
        CHECK(a.density.evaluations == b.density.evaluations);
        CHECK(fs::exists(dir / "continued" / "snapshot_0008.h5"));  // the series goes on: 0, 0.025, ..., 0.2
        // the project's own comparison finds the two folders the same, summary results included
        CHECK(rsph::test::same_run(dir / "straight", dir / "continued"));
        CHECK_THROWS_AS(rsph::run_shock_tube(case_params("shock_tube_test1.yaml", {scheme, "checkpoint.interval=0.05",
                                                                                   "output.interval=0.025", "t_end=0.3", "cfl=0.2"}),
                                             cont),
                        rsph::io::ParamError);
        fs::remove_all(dir);
    }
}

TEST_CASE("shock tube: continuing another build's checkpoint says that it is not bitwise") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("rsph_tube_build_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    auto params = [](const char* t_end) {
        return rsph::test::case_params("shock_tube_test1.yaml", {"checkpoint.interval=0.05", t_end});
    };
    rsph::ShockTubeOptions first;
    first.out = dir;
    REQUIRE(rsph::run_shock_tube(params("t_end=0.05"), first).failure.empty());
    rsph::ShockTubeOptions cont = first;
    cont.restart = dir;
    // stderr of a continuation
    auto continued = [&] {
        std::ostringstream err;
        std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
        const auto r = rsph::run_shock_tube(params("t_end=0.06"), cont);
        std::cerr.rdbuf(old);
        REQUIRE(r.failure.empty());
        return err.str();
    };
    const fs::path ckpt = dir / "checkpoint.bin";
    const std::string& id = rsph::io::build_id();
    const std::string first_checkpoint = rsph::test::file_bytes(ckpt);
    CHECK(nlohmann::json::parse(rsph::test::split_checkpoint(first_checkpoint).header).at("build_id") == id);  // names this build
    CHECK(continued().find("was written by build") == std::string::npos);

    // the same checkpoint as if another build had written it (its header sealed again)
    const std::string other(id.size(), id[0] == '0' ? '1' : '0');
    rsph::test::put_bytes(ckpt, first_checkpoint);
    rsph::test::reseal_header(ckpt, [&](nlohmann::json& h) { h["build_id"] = other; });
    const std::string note = continued();
    CAPTURE(note);
    CHECK(note.find("was written by build " + other) != std::string::npos);
    CHECK(note.find("this is build " + id) != std::string::npos);
    fs::remove_all(dir);
}
