// A shock tube continued from its checkpoint (rsph run --restart) is bitwise the run that never
// stopped: particles, snapshot series, L1 errors, the conserved totals of t = 0 and the stage
// counters of the whole run; a changed key other than t_end is refused. A checkpoint written by
// another build is continued with a note.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <unistd.h>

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
        // the counters cover the whole run: one pair-force stage per step, and the rebuilds of
        // both parts (plus the one a continued run starts with)
        const auto forces = static_cast<int>(rsph::Stage::pair_forces);
        CHECK(a.timers.calls[forces] == b.timers.calls[forces]);
        CHECK(a.timers.neighbour_rebuilds >= b.timers.neighbour_rebuilds);
        CHECK(a.timers.neighbour_rebuilds <= b.timers.neighbour_rebuilds + 1);
        CHECK(fs::exists(dir / "continued" / "snapshot_0008.h5"));  // the series goes on: 0, 0.025, ..., 0.2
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
    std::string bytes;
    {
        std::ifstream in(ckpt, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string& id = rsph::io::build_id();
    const auto at = bytes.find("\"build_id\":\"" + id + "\"");
    REQUIRE(at != std::string::npos);  // the header names this build
    CHECK(continued().find("was written by build") == std::string::npos);

    // the same checkpoint as if another build had written it (an ID of the same length)
    bytes.replace(bytes.find(id, at), id.size(), std::string(id.size(), id[0] == '0' ? '1' : '0'));
    std::ofstream(ckpt, std::ios::binary | std::ios::trunc) << bytes;
    const std::string note = continued();
    CAPTURE(note);
    CHECK(note.find("was written by build " + std::string(id.size(), id[0] == '0' ? '1' : '0')) != std::string::npos);
    CHECK(note.find("this is build " + id) != std::string::npos);
    fs::remove_all(dir);
}
