// The real `rsph` binary on case files written to a fresh directory: every bad input exits
// non-zero with one stderr line naming the key and the file and leaves no output folder; a tiny
// good case writes the whole output folder with nothing temporary left; --help lists every key.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/registry.hpp"

#include "cases/free_jet_case.hpp"
#include "cases/shock_tube_case.hpp"
#include "io/params.hpp"

namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        static std::atomic<int> counter{0};
        path = fs::temp_directory_path() /
               ("rsph_test_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::string slurp(const fs::path& f) {
    std::ifstream is(f, std::ios::binary);
    std::ostringstream os;
    os << is.rdbuf();
    return os.str();
}

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream is(s);
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
}

struct Result {
    int code = -1;
    std::string out, err;
};

// Run `rsph <args>` with `dir` as working directory, stdout and stderr to files there.
Result run_rsph(const fs::path& dir, const std::string& args) {
    const fs::path o = dir / "stdout.txt", e = dir / "stderr.txt";
    const std::string cmd = "cd '" + dir.string() + "' && '" RSPH_BINARY "' " + args + " > '" + o.string() +
                            "' 2> '" + e.string() + "'";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(o);
    r.err = slurp(e);
    fs::remove(o);
    fs::remove(e);
    return r;
}

const std::string test1 = R"(case: shock_tube
description: "Test 1, tiny"
gamma: 1.4
left:  {rho: 1.0, p: 1.0, v: 0}
right: {rho: 0.25, p: 0.1795, v: 0}
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 0.02
t_end: 0.02
boundary: far_field
)";

// `text` with the line starting with `prefix` replaced (empty: deleted).
std::string with_line(const std::string& text, const std::string& prefix, const std::string& line) {
    std::string out;
    for (const auto& l : lines_of(text)) {
        if (l.rfind(prefix, 0) == 0) {
            if (!line.empty()) out += line + "\n";
        } else {
            out += l + "\n";
        }
    }
    return out;
}

// 'key', as the messages quote it.
std::string quoted(const std::string& key) {
    std::string q;
    q.reserve(key.size() + 2);
    q.push_back('\'');
    q.append(key);
    q.push_back('\'');
    return q;
}

void write(const fs::path& f, const std::string& text) {
    std::ofstream os(f, std::ios::binary);
    os << text;
}

}  // namespace

TEST_CASE("cli: bad case files fail with one line naming the key and the file, and write nothing") {
    struct Bad {
        const char* name;
        std::string text;
        const char* key;  // null: the file as a whole (its size, its aliases)
    };
    const std::vector<Bad> cases = {
        {"unknown_key", test1 + "colour: blue\n", "colour"},
        {"missing_key", with_line(test1, "left:", "left: {p: 1.0, v: 0}"), "left.rho"},
        {"wrong_type", with_line(test1, "mass:", "mass: abc"), "mass"},
        {"rho_negative", with_line(test1, "left:", "left: {rho: -1, p: 1.0, v: 0}"), "left.rho"},
        {"rho_zero", with_line(test1, "right:", "right: {rho: 0, p: 0.1795, v: 0}"), "right.rho"},
        {"p_zero", with_line(test1, "right:", "right: {rho: 0.25, p: 0, v: 0}"), "right.p"},
        {"p_negative", with_line(test1, "left:", "left: {rho: 1.0, p: -2, v: 0}"), "left.p"},
        {"t_end_zero", with_line(test1, "t_end:", "t_end: 0"), "t_end"},
        {"t_end_negative", with_line(test1, "t_end:", "t_end: -0.1"), "t_end"},
        {"unknown_scheme", test1 + "scheme: foo\n", "scheme"},
        {"unknown_riemann", test1 + "riemann: godunov\n", "riemann"},
        {"x_interface_outside", with_line(test1, "x_interface:", "x_interface: 0.9"), "x_interface"},
        // sizes and step counts that would hang or exhaust the machine, refused before any allocation
        {"mass_5e8_particles", with_line(test1, "mass:", "mass: 1e-9"), "mass"},
        {"mass_1e-20", with_line(test1, "mass:", "mass: 1e-20"), "mass"},
        {"mass_subnormal", with_line(test1, "mass:", "mass: 1e-310"), "mass"},
        {"mass_too_few_particles", with_line(test1, "mass:", "mass: 0.1"), "mass"},
        {"x_range_1e308", with_line(with_line(test1, "x_min:", "x_min: -1e308"), "x_max:", "x_max: 1e308"), "x_max"},
        {"h_factor_tiny", test1 + "h_factor: 1e-300\n", "h_factor"},
        {"h_factor_huge", test1 + "h_factor: 1e6\n", "h_factor"},
        {"h_max_iterations_wraps", test1 + "h_max_iterations: 4294967296\n", "h_max_iterations"},
        {"output_interval_tiny", test1 + "output.interval: 1e-300\n", "output.interval"},
        {"checkpoint_interval_tiny", test1 + "checkpoint.interval: 1e-12\n", "checkpoint.interval"},
        {"t_end_1e10_steps", with_line(test1, "t_end:", "t_end: 1e10"), "t_end"},
        {"cfl_above_1", test1 + "cfl: 2\n", "cfl"},
        {"sample_range_above_1", test1 + "rsph.sample_range: 2\n", "rsph.sample_range"},
        {"max_particles_exceeded", test1 + "limits.max_particles: 10\n", "mass"},
        {"max_memory_exceeded", test1 + "limits.max_memory: 1000\n", "mass"},
        {"max_particles_beyond_indexing", test1 + "limits.max_particles: 1e10\n", "limits.max_particles"},
    };
    TempDir tmp;
    auto check_refused = [&](const Bad& c) {
        CAPTURE(c.name);
        const fs::path file = tmp.path / (std::string(c.name) + ".yaml");
        const fs::path out = tmp.path / (std::string("out_") + c.name);
        write(file, c.text);
        const Result r = run_rsph(tmp.path, "run '" + file.string() + "' --out '" + out.string() + "' --quiet --threads 1");
        CAPTURE(r.err);
        CHECK(r.code == 2);
        const auto lines = lines_of(r.err);
        CHECK(lines.size() == 1);
        if (!lines.empty()) {
            CHECK(lines[0].find(file.string()) != std::string::npos);
            if (c.key) CHECK(lines[0].find(quoted(c.key)) != std::string::npos);
        }
        CHECK_FALSE(fs::exists(out));
    };
    for (const auto& c : cases) check_refused(c);
    // the free jet's keys: the coarse preset with one line changed
    const std::string jet = slurp(fs::path(RSPH_SOURCE_DIR) / "cases" / "free_jet_small.yaml");
    const std::vector<Bad> jet_cases = {
        {"jet_unknown_key", jet + "nozzle_angle: 3\n", "nozzle_angle"},
        {"jet_missing_spacing", with_line(jet, "spacing:", ""), "spacing"},
        {"jet_spacing_negative", with_line(jet, "spacing:", "spacing: -4"), "spacing"},
        {"jet_speed_zero", with_line(jet, "nozzle:", "nozzle: {radius: 8.0, speed: 0}"), "nozzle.speed"},
        {"jet_nozzle_too_wide", with_line(jet, "nozzle:", "nozzle: {radius: 40.0, speed: 500.0}"), "nozzle.radius"},
        {"jet_ambient_p_zero", with_line(jet, "ambient:", "ambient: {p: 0, T: 273.0}"), "ambient.p"},
        {"jet_box_wrong_type", with_line(jet, "box:", "box: {x: wide, y: 64.0, z: 192.0}"), "box.x"},
        {"jet_unknown_scheme", with_line(jet, "scheme:", "scheme: godunov"), "scheme"},
        {"jet_spacing_0.01", with_line(jet, "spacing:", "spacing: 0.01"), "spacing"},
        {"jet_box_x_wraps_int", with_line(jet, "box:", "box: {x: 17179869184, y: 64.0, z: 192.0}"), "spacing"},
    };
    for (const auto& c : jet_cases) check_refused(c);
    // the file itself: map aliases that flatten to 2^40 keys, and over 1 MiB
    check_refused({"alias_bomb", slurp(fs::path(RSPH_SOURCE_DIR) / "tests" / "unit" / "alias_bomb.yaml"), nullptr});
    check_refused({"over_1_MiB", test1 + "# " + std::string(1 << 20, 'x') + "\n", nullptr});
    // --set is validated the same way, and the default output folder is not created either
    write(tmp.path / "good.yaml", test1);
    const Result r = run_rsph(tmp.path, "run good.yaml --set left.density=1 --quiet");
    CHECK(r.code != 0);
    CHECK(lines_of(r.err).size() == 1);
    CHECK(r.err.find("good.yaml") != std::string::npos);
    CHECK(r.err.find(quoted("left.density")) != std::string::npos);
    CHECK_FALSE(fs::exists(tmp.path / "out"));
    // a missing case file
    const Result missing = run_rsph(tmp.path, "run no_such_case.yaml --quiet");
    CHECK(missing.code != 0);
    CHECK(missing.err.find("no_such_case.yaml") != std::string::npos);
    CHECK_FALSE(fs::exists(tmp.path / "out"));
}

TEST_CASE("cli: a tiny good case writes the whole output folder") {
    TempDir tmp;
    const fs::path file = tmp.path / "tiny.yaml";
    const fs::path out = tmp.path / "result";
    write(file, test1);
    const Result r = run_rsph(tmp.path, "run '" + file.string() + "' --out '" + out.string() + "' --quiet --threads 1");
    CAPTURE(r.err);
    CAPTURE(r.out);
    REQUIRE(r.code == 0);
    CHECK(r.err.empty());
    CHECK(fs::is_regular_file(out / "snapshot_0000.h5"));
    CHECK(fs::is_regular_file(out / "snapshots.xmf"));
    CHECK(fs::is_regular_file(out / "summary.json"));
    CHECK(fs::is_regular_file(out / "exact.csv"));

    std::vector<std::string> snapshots;
    std::size_t tmp_files = 0;
    for (const auto& e : fs::directory_iterator(out)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".h5") snapshots.push_back(name);
        if (e.path().extension() == ".tmp" || name.find(".tmp") != std::string::npos) ++tmp_files;
    }
    CHECK(tmp_files == 0);
    // output.interval 0: the initial and the final snapshot, both in the index
    CHECK(snapshots.size() == 2);
    CHECK(fs::is_regular_file(out / "snapshot_0001.h5"));
    const std::string xmf = slurp(out / "snapshots.xmf");
    CHECK(xmf.find("snapshot_0000.h5") != std::string::npos);
    CHECK(xmf.find("snapshot_0001.h5") != std::string::npos);

    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    CHECK(summary.at("status") == "ok");
    CHECK(summary.at("time").get<double>() == doctest::Approx(0.02));
    CHECK(summary.at("parameters").at("mass").get<double>() == 0.02);
    CHECK(summary.at("parameters").at("scheme") == "rsph");
    CHECK(slurp(out / "exact.csv").rfind("x,rho,v,p,e\n", 0) == 0);
}

TEST_CASE("cli: --help lists every key with its default") {
    TempDir tmp;
    for (const char* args : {"--help", "run --help"}) {
        CAPTURE(args);
        const Result r = run_rsph(tmp.path, args);
        CHECK(r.code == 0);
        const std::string text = r.out + r.err;
        for (const auto& k : rsph::shock_tube_schema().keys) {
            CAPTURE(k.path);
            const std::string def = k.default_value ? (k.default_value->empty() ? "\"\"" : *k.default_value) : "REQUIRED";
            bool found = false;
            for (const auto& l : lines_of(text))
                if (l.rfind("  " + k.path + " (", 0) == 0 && l.find("= " + def) != std::string::npos) found = true;
            CHECK(found);
        }
        CHECK(text.find("  rsph.sample_range (a number) = 0.6") != std::string::npos);
        CHECK(text.find("  sph.alpha (a number) = 1.0") != std::string::npos);
        CHECK(text.find("  h_factor (a number) = auto  (>= 0.6, <= 3, or auto)") != std::string::npos);  // with its range
        CHECK(text.find("  limits.max_particles (a number) = 5e7  (>= 8, <= 4294967295)") != std::string::npos);
        CHECK(text.find("  left.rho (a number) = REQUIRED") != std::string::npos);
    }
    CHECK_FALSE(fs::exists(tmp.path / "out"));
}

// Command-line errors: exit 2 and one line that states the range readably, as for case files;
// counts in scientific notation are accepted; --threads beyond the hardware is cut to it, with a note.
TEST_CASE("cli: bad command lines exit 2 with one line; counts may be written 4e7; --threads is cut to the hardware") {
    TempDir tmp;
    write(tmp.path / "tiny.yaml", test1);
    struct Bad {
        const char* args;
        const char* says;  // the whole line, or its start
    };
    for (const Bad& c : {Bad{"run tiny.yaml --threads -1", "rsph: error: --threads: expected a whole number >= 0, got '-1'"},
                         Bad{"run tiny.yaml --threads abc", "rsph: error: --threads: expected a whole number >= 0, got 'abc'"},
                         Bad{"run tiny.yaml --progress-every 0.5", "rsph: error: --progress-every: expected a whole number from 1 to "},
                         Bad{"run tiny.yaml --frobnicate", "rsph: error: The following argument was not expected: --frobnicate"},
                         Bad{"", "rsph: error: A subcommand is required"},
                         Bad{"converge tiny.yaml --levels 20", "rsph: error: --levels: expected a whole number from 2 to 12, got '20'"},
                         Bad{"converge tiny.yaml --mass -1", "rsph: error: --mass: expected a number > 0, got '-1'"},
                         Bad{"bench --dim 4", "rsph: error: --dim: expected a whole number from 1 to 3, got '4'"},
                         Bad{"bench --n 1e400", "rsph: error: --n: expected a whole number from 1 to 4294967295, got '1e400'"},
                         Bad{"bench --n 4e9 --dim 1", "rsph: error: --n 4e+09: 4e+09 particles need about "},
                         Bad{"bench --steps 0", "rsph: error: --steps: expected a whole number from 1 to "},
                         Bad{"bench --scheme foo --n 100", "rsph: error: --scheme: unknown scheme 'foo'"}}) {
        CAPTURE(c.args);
        const Result r = run_rsph(tmp.path, c.args);
        CAPTURE(r.err);
        CHECK(r.code == 2);
        const auto lines = lines_of(r.err);
        REQUIRE(lines.size() == 1);
        CHECK(lines[0].rfind(c.says, 0) == 0);
    }
    CHECK_FALSE(fs::exists(tmp.path / "out"));
    const Result bench = run_rsph(tmp.path, "bench --dim 1 --n 1e3 --steps 1e0 --threads 1");
    CAPTURE(bench.err);
    CHECK(bench.code == 0);
    CHECK(nlohmann::json::parse(bench.out).at("particles") == 1000);
    const Result many = run_rsph(tmp.path, "run tiny.yaml --quiet --threads 1e5 --out result");
    CHECK(many.code == 0);
    const auto note = lines_of(many.err);
    REQUIRE(note.size() == 1);
    CHECK(note[0].rfind("rsph: note: --threads 100000: this machine runs ", 0) == 0);
    CHECK(nlohmann::json::parse(slurp(tmp.path / "result" / "summary.json")).at("threads").get<int>() < 100000);
}

TEST_CASE("cli: --version names the version and the build; keys prints the schema; converge refuses a case it cannot score") {
    TempDir tmp;
    const Result v = run_rsph(tmp.path, "--version");
    CHECK(v.code == 0);
    const std::string prefix = std::string("rsph ") + RSPH_VERSION_STRING + " (build ";
    REQUIRE(v.out.rfind(prefix, 0) == 0);
    const std::string id = v.out.substr(prefix.size(), v.out.size() - prefix.size() - 2);  // the GNU build ID of rsph
    CHECK(v.out.substr(prefix.size() + id.size()) == ")\n");
    CHECK(id.size() >= 16);
    CHECK(id.find_first_not_of("0123456789abcdef") == std::string::npos);
    const Result k = run_rsph(tmp.path, "keys --markdown");
    CHECK(k.code == 0);
    std::vector<const rsph::io::Schema*> schemas;
    for (const auto& e : rsph::case_registry()) schemas.push_back(&e.schema());
    CHECK(k.out == rsph::io::describe_schemas_markdown(schemas));
    const Result c = run_rsph(tmp.path, "converge '" RSPH_SOURCE_DIR "/cases/free_jet_small.yaml'");
    CHECK(c.code == 2);
    CHECK(lines_of(c.err).size() == 1);
    CHECK(c.err.find("free_jet_small.yaml: key 'case': rsph converge needs a case with a reference solution (shock_tube, gresho, noh); this file is 'free_jet'") != std::string::npos);
    CHECK_FALSE(fs::exists(tmp.path / "out"));
}

// Test 2 of Table 1 with SPH and no viscosity at cfl = 1 drives e below zero behind the shock
// (step 1692, t = 0.058, particle id 153 on this build): the run stops at that step, names it and
// the particle, exits 3 and keeps the snapshots written before, the last good one included.
TEST_CASE("cli: a run whose state turns non-physical stops, names the step and particle, keeps its snapshots") {
    TempDir tmp;
    const fs::path file = tmp.path / "unstable.yaml";
    const fs::path out = tmp.path / "result";
    write(file, R"(case: shock_tube
left:  {rho: 1.0, p: 1.0, v: 0}
right: {rho: 0.5, p: 0.2, v: 0}
x_min: -0.4
x_max: 0.4
mass: 0.003
t_end: 0.2
scheme: sph
sph: {alpha: 0, beta: 0}
cfl: 1.0
output.interval: 0.02
)");
    const Result r = run_rsph(tmp.path, "run '" + file.string() + "' --out '" + out.string() + "' --quiet");
    CAPTURE(r.err);
    CHECK(r.code == 3);
    const auto err = lines_of(r.err);
    REQUIRE(!err.empty());
    CHECK(err[0].find(file.string()) != std::string::npos);
    CHECK(err[0].find("state turned non-physical at step ") != std::string::npos);
    CHECK(err[0].find("particle id ") != std::string::npos);
    CHECK(err[0].find("e = -") != std::string::npos);
    CHECK(err.back() == "rsph: the last good snapshot, snapshot_0002.h5, is kept in " + out.string());
    // t = 0, 0.02 and 0.04 were written before the failure at t ~ 0.058; nothing after, nothing temporary
    for (const char* s : {"snapshot_0000.h5", "snapshot_0001.h5", "snapshot_0002.h5"})
        CHECK(fs::is_regular_file(out / s));
    std::size_t snapshots = 0, tmp_files = 0;
    for (const auto& e : fs::directory_iterator(out)) {
        const std::string name = e.path().filename().string();
        snapshots += name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".h5";
        tmp_files += name.find(".tmp") != std::string::npos;
    }
    CHECK(snapshots == 3);
    CHECK(tmp_files == 0);
    REQUIRE(fs::is_regular_file(out / "summary.json"));
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    CHECK(summary.at("status") == "failed");
    CHECK(summary.at("failure").get<std::string>() == err[0].substr(err[0].find("state turned")));
    CHECK(summary.at("time").get<double>() < 0.2);
}
