// The run estimate (io/limits): the counts agree with the set-up functions, the memory model with
// its measurements, each limit is refused by one ParamError naming the key, raising the limit lets
// the keys through (nothing is allocated to check them), and counts never wrap when narrowed.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "cases/free_jet_case.hpp"
#include "cases/shock_tube_case.hpp"
#include "core/activity.hpp"
#include "io/limits.hpp"
#include "kernels/gaussian.hpp"

using namespace rsph;
using io::ParamError;

namespace {

const io::Schema& schema_for(const std::string& name, const std::string& src) {
    if (name == "shock_tube") return shock_tube_schema();
    if (name == "free_jet") return free_jet_schema();
    throw ParamError(src + ": key 'case': unknown case '" + name + "'");
}

const std::filesystem::path cases = std::filesystem::path(RSPH_SOURCE_DIR) / "cases";
const std::string tube = (cases / "shock_tube_test1.yaml").string();  // Test 1: m = 0.003 on [-0.4, 0.4]

io::Params tube_params(const std::vector<std::string>& sets = {}) { return io::load_params(tube, sets, schema_for); }
io::Params jet_params(const std::vector<std::string>& sets = {}) {
    return io::load_params(cases / "free_jet_small.yaml", sets, schema_for);
}

// The message of shock_tube_from_params on `sets`, which must name `key`.
std::string tube_refusal(const std::vector<std::string>& sets, const std::string& key) {
    const auto p = tube_params(sets);
    try {
        shock_tube_from_params(p);
    } catch (const ParamError& e) {
        const std::string msg = e.what();
        CAPTURE(msg);
        CHECK(msg.find(tube + ": key '" + key + "'") == 0);
        return msg;
    }
    FAIL("no ParamError");
    return {};
}

}  // namespace

TEST_CASE("limits: the tube's estimate counts the particles make_shock_tube lays") {
    for (const char* boundary : {"far_field", "periodic"})
        for (const char* mass : {"0.003", "0.0007", "0.02"}) {
            CAPTURE(boundary);
            CAPTURE(mass);
            const auto p = tube_params({std::string("boundary=") + boundary, std::string("mass=") + mass, "match_density=false"});
            const auto s = shock_tube_from_params(p);
            const auto e = shock_tube_estimate(p, s);
            Box<1> box;
            const auto parts = make_shock_tube(s, GaussianKernel<1>::support_factor, box);
            std::size_t fluid = 0;
            for (auto k : parts.kind) fluid += k == ParticleKind::fluid;
            CHECK(e.particles == static_cast<double>(parts.size()));
            CHECK(e.fluid == static_cast<double>(fluid));
        }
    // Test 1: 133 + 33 fluid, 6 far-field layers a side; dt from the left state's 2c, as the run's first step
    const auto p = tube_params();
    const auto e = shock_tube_estimate(p, shock_tube_from_params(p));
    CHECK(e.particles == 178);
    CHECK(e.dt == doctest::Approx(0.25 * 0.9 * 0.003 / (2.0 * std::sqrt(1.4))));
    CHECK(e.snapshots == 2);
    CHECK(e.checkpoints == 0);
    CHECK(e.steps == doctest::Approx(0.17 / e.dt));
}

TEST_CASE("limits: the jet's estimate counts make_free_jet's lattice and the inflow of t_end") {
    const auto p = jet_params();
    const auto s = free_jet_from_params(p);
    const auto e = free_jet_estimate(p, s);
    Particles<3> parts;
    Box<3> box;
    make_free_jet(s, GaussianKernel<3>::support_factor, parts, box);
    const double inflow = std::ceil(M_PI * 8.0 * 8.0 * 500.0 * 0.4 / 64.0);  // 629 over 0.4 s
    CHECK(e.particles == static_cast<double>(parts.size()) + inflow);
    CHECK(e.fluid == 16 * 16 * 48);
    CHECK(e.snapshots == 5);  // t = 0, 0.1, 0.2, 0.3, 0.4
    CHECK(e.checkpoints == 4);
    // dt = cfl h / (c_a + c_j + 3 v_j) where the inflow meets the ambient: 4.16e-4 s, the run's first step
    CHECK(e.dt == doctest::Approx(0.25 * 0.9 * 4.0 / (2.0 * std::sqrt(1.4 * 287.0 * 273.0) + 1500.0)));
}

TEST_CASE("limits: the memory model is within -5 % / +17 % of the measured peaks") {
    struct Point {
        int d;
        double h_factor, measured;
    };
    // peak resident set over the particles, the fixed part subtracted (io/limits.hpp)
    for (const Point& m : {Point{1, 0.6, 500}, Point{1, 0.9, 456}, Point{1, 1.8, 497}, Point{1, 2.7, 518},
                           Point{3, 0.6, 859}, Point{3, 0.9, 1028}, Point{3, 1.2, 1767}, Point{3, 1.5, 2544},
                           Point{3, 2.0, 4384}, Point{3, 3.0, 12555}}) {
        CAPTURE(m.d);
        CAPTURE(m.h_factor);
        const double ratio = io::bytes_per_particle(m.d, m.h_factor) / m.measured;
        CHECK(ratio > 0.95);
        CHECK(ratio < 1.17);
    }
    CHECK(io::memory_bytes(3, 0.9, 1e6) == doctest::Approx(20.0 * 1024 * 1024 + (850.0 + 480.0 * 0.729) * 1e6));
    // snapshots and checkpoints as measured: 100 B and 173 B per particle
    CHECK(io::snapshot_bytes(166563) == doctest::Approx(16665268).epsilon(0.05));
    CHECK(io::checkpoint_bytes(32256) == doctest::Approx(5581644).epsilon(0.05));
}

TEST_CASE("limits: snapshot, checkpoint and step counts as run_loop writes and takes them") {
    CHECK(io::snapshot_count(0.17, 0.0) == 2);
    CHECK(io::snapshot_count(0.4, 0.1) == 5);
    CHECK(io::snapshot_count(0.45, 0.1) == 6);  // 0, 0.1, ..., 0.4, 0.45
    CHECK(io::snapshot_count(0.1, 0.5) == 2);
    CHECK(io::snapshot_count(1.0, 1e-300) > 1e299);
    CHECK(io::checkpoint_count(0.4, 0.0) == 0);
    CHECK(io::checkpoint_count(0.4, 0.1) == 4);
    CHECK(io::step_count(1.0, 0.01, 2, 0) == doctest::Approx(100));
    CHECK(io::step_count(1.0, 0.5, 11, 0) == 10);  // one step at least per output time
    CHECK(io::step_count(1.0, 0.5, 2, 20) == 20);
}

TEST_CASE("limits: each limit refuses with its key, and raising it lets the keys through") {
    // too many particles: the count's key, the limit and how to raise it
    std::string msg = tube_refusal({"mass=1e-9"}, "mass");
    CHECK(msg.find("5e+08 particles") != std::string::npos);
    CHECK(msg.find("limits.max_particles = 5e+07 (--set limits.max_particles=5.01e+08 to allow it)") != std::string::npos);
    // raised, the memory comes next: 5e8 particles of 1D need about 250 GB
    msg = tube_refusal({"mass=1e-9", "limits.max_particles=6e8", "limits.max_memory=1e9"}, "mass");
    CHECK(msg.find("of memory") != std::string::npos);
    CHECK(msg.find("more than limits.max_memory = 953.7 MiB") != std::string::npos);
    CHECK(msg.find("--set limits.max_memory=") != std::string::npos);
    // raised too (and the 1.8e9 steps they take), the keys are accepted: nothing was allocated to check them
    CHECK(shock_tube_from_params(tube_params({"mass=1e-9", "limits.max_particles=6e8", "limits.max_memory=1e12",
                                              "limits.max_steps=2e9"}))
              .mass == 1e-9);
    // the machine's own memory without limits.max_memory
    if (io::physical_memory_bytes() < 1e15) {
        msg = tube_refusal({"mass=2e-10", "limits.max_particles=4e9"}, "mass");
        CHECK(msg.find("this machine has") != std::string::npos);
    }
    // beyond what 32-bit neighbour indices can hold, whatever the limit
    CHECK(tube_refusal({"mass=1e-20"}, "mass").find("more than the 4294967295 a run can index") != std::string::npos);
    CHECK(tube_refusal({"mass=1e-310"}, "mass").find("more particles than can be counted") != std::string::npos);
    // snapshots, checkpoints and steps, each with its limit
    CHECK(tube_refusal({"output.interval=1e-6"}, "output.interval").find("limits.max_snapshots = 10000") != std::string::npos);
    CHECK_NOTHROW(shock_tube_from_params(tube_params({"output.interval=1e-6", "limits.max_snapshots=2e5"})));
    CHECK(tube_refusal({"checkpoint.interval=1e-6"}, "checkpoint.interval").find("limits.max_checkpoints") != std::string::npos);
    msg = tube_refusal({"t_end=1e6"}, "t_end");
    CHECK(msg.find("time steps (t_end / dt, dt = cfl h / vsig = 0.000285") != std::string::npos);
    CHECK(msg.find("limits.max_steps = 1e+07") != std::string::npos);
    CHECK_NOTHROW(shock_tube_from_params(tube_params({"t_end=1e3", "limits.max_steps=1e7"})));
    // steps forced by outputs rather than the run's length name the interval
    msg = tube_refusal({"output.interval=1e-7", "limits.max_snapshots=1e9", "limits.max_steps=1e5"}, "output.interval");
    CHECK(msg.find("one step at least per output and checkpoint time") != std::string::npos);
    // too few fluid particles
    CHECK(tube_refusal({"mass=0.2", "right.rho=1"}, "mass")
              .find("gives 16 particles (2 left, 2 right, 12 far-field): a run needs at least 8 fluid particles") !=
          std::string::npos);
}

TEST_CASE("limits: the jet's box and spacing keys cannot wrap its lattice") {
    for (const char* set : {"spacing=0.01", "box.x=17179869184", "box.z=4294967296"}) {
        CAPTURE(set);
        const auto p = jet_params({set});
        try {
            free_jet_from_params(p);
            FAIL("no ParamError");
        } catch (const ParamError& e) {
            const std::string msg = e.what();
            CAPTURE(msg);
            CHECK(msg.find("key 'spacing'") != std::string::npos);
            CHECK(msg.find("(box.x, box.y, box.z)") != std::string::npos);
        }
    }
    // the set-up itself refuses a lattice that would not fit its integers, without the case's checks
    FreeJetSetup s;
    s.box_x = 4.0 * 4294967296.0;
    Particles<3> parts;
    Box<3> box;
    CHECK_THROWS_AS(make_free_jet(s, 3.0, parts, box), std::out_of_range);
    ShockTubeSetup t;
    t.mass = 1e-300;
    Box<1> tb;
    CHECK_THROWS_AS(make_shock_tube(t, 3.0, tb), std::out_of_range);
}

TEST_CASE("limits: disk, memory and counts of the machine") {
    CHECK(io::physical_memory_bytes() > 1e8);
    const auto tmp = std::filesystem::temp_directory_path();
    const auto free_here = io::free_disk_bytes(tmp / "no" / "such" / "folder");  // its nearest existing ancestor
    REQUIRE(free_here);
    CHECK(*free_here > 0.0);
    const auto p = tube_params();
    io::RunEstimate e = shock_tube_estimate(p, shock_tube_from_params(p));
    CHECK_NOTHROW(io::check_disk(p, e, tmp / "rsph_limits_out"));
    e.snapshots = 1e4;
    e.snapshot_particles = 4e9;  // 400 GB a snapshot
    e.checkpoints = 3;
    try {
        io::check_disk(p, e, tmp / "rsph_limits_out");
        FAIL("no ParamError");
    } catch (const ParamError& err) {
        const std::string msg = err.what();
        CAPTURE(msg);
        CHECK(msg.find(tube + ": key 'output.interval': 10000 snapshots of about ") == 0);
        CHECK(msg.find(" free at ") != std::string::npos);
    }
    // the snapshots a continued run finds written need no more room
    e.snapshot_particles = 1e6;
    CHECK_NOTHROW(io::check_disk(p, e, tmp / "rsph_limits_out", 1e4));
}

TEST_CASE("limits: counts are narrowed only when they fit, and the texts") {
    CHECK(io::narrow_count(12.0, 100.0, "x") == 12);
    CHECK_THROWS_AS(io::narrow_count(101.0, 100.0, "x"), std::out_of_range);
    CHECK_THROWS_AS(io::narrow_count(-1.0, 100.0, "x"), std::out_of_range);
    CHECK_THROWS_AS(io::narrow_count(std::numeric_limits<double>::infinity(), 100.0, "x"), std::out_of_range);
    CHECK_THROWS_AS(io::narrow_count(std::nan(""), 100.0, "x"), std::out_of_range);
    CHECK(io::count_text(178) == "178");
    CHECK(io::count_text(5e7) == "5e+07");
    CHECK(io::count_text(4294967295.0) == "4.29e+09");
    CHECK(io::number_text(4294967295.0) == "4294967295");
    CHECK(io::number_text(5e7) == "5e+07");
    CHECK(io::number_text(5.01e8) == "5.01e+08");
    CHECK(io::count_text(1.7e299) == "1.7e+299");
    CHECK(io::bytes_text(512) == "512 B");
    CHECK(io::bytes_text(1.5 * 1024 * 1024 * 1024) == "1.5 GiB");
}

TEST_CASE("limits: what an out-of-memory line says was being done") {
    activity::set("setting up the case (178 particles)");
    CHECK(activity::describe() == "while setting up the case (178 particles)");
    activity::enter_stage("density", 12, 350000);
    CHECK(activity::describe() == "in the density stage of step 13 (350000 particles)");
    activity::leave_stage();
    CHECK(activity::describe() == "at step 13, after its density stage (350000 particles)");
    activity::set("");
}
