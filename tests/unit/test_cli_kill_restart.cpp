// A free-jet run killed with SIGKILL keeps a complete checkpoint (it is written under a temporary
// name and renamed) and `rsph run --restart DIR` finishes it; its summary.json has the whole run's
// counters, jet fronts and stage times; cases/free_jet_status.py reports both states; --restart of
// the finished run says that there is nothing to do.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

// stdout of cases/free_jet_status.py on `out` (the comparison's layout: out/<run>/), with an
// optional T_END argument.
std::string comparison_status(const fs::path& out, const std::string& t_end = "") {
    const fs::path log = out / "status.txt";
    const std::string cmd = "/usr/bin/python3 '" + std::string(RSPH_SOURCE_DIR) + "/cases/free_jet_status.py' '" +
                            out.string() + "' " + t_end + " > '" + log.string() + "' 2>&1";
    if (std::system(cmd.c_str()) != 0) return "failed";
    std::ifstream is(log);
    return std::string(std::istreambuf_iterator<char>(is), {});
}

}  // namespace

TEST_CASE("cli: SIGKILL loses at most one checkpoint interval; --restart completes the run") {
    const fs::path dir = fs::temp_directory_path() / ("rsph_kill_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string bin = RSPH_BINARY;
    const std::string kase = std::string(RSPH_SOURCE_DIR) + "/cases/free_jet_small.yaml";
    const std::string keys = " --set t_end=0.05 --set checkpoint.interval=0.005 --set output.interval=0.01 --quiet";
    // killed with SIGKILL shortly after its first checkpoint (the run takes ~8 s on 2 cores)
    const fs::path ckpt = dir / "rsph" / "checkpoint.bin";
    const std::string run = "(" + bin + " run " + kase + keys + " --out " + (dir / "rsph").string() + " > " +
                            (dir / "log").string() + " 2>&1 & pid=$!; while [ ! -f " + ckpt.string() +
                            " ] && kill -0 $pid 2>/dev/null; do sleep 0.05; done; sleep 0.3; kill -9 $pid 2>/dev/null;"
                            " wait $pid 2>/dev/null; echo $? > " + (dir / "status").string() + ")";
    REQUIRE(std::system(run.c_str()) == 0);
    std::ifstream st(dir / "status");
    int code = -1;
    st >> code;
    CHECK((code == 137 || code == 0));  // killed, or finished first on a fast machine
    REQUIRE(fs::exists(dir / "rsph" / "checkpoint.bin"));
    for (const auto& e : fs::directory_iterator(dir / "rsph"))
        if (e.path().extension() == ".h5") CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
    // the comparison's status script sees the run at its checkpoint
    const std::string killed = comparison_status(dir);
    CAPTURE(killed);
    CHECK((killed.find("rsph      at t = ") != std::string::npos || code == 0));
    CHECK(killed.find("gsph      not started") != std::string::npos);
    const std::string cont = bin + " run " + kase + keys + " --restart " + (dir / "rsph").string() + " > " +
                             (dir / "log2").string() + " 2>&1";
    CHECK(std::system(cont.c_str()) == 0);
    CHECK(fs::exists(dir / "rsph" / "snapshot_0005.h5"));  // t = 0, 0.01, ..., 0.05
    std::ifstream csv(dir / "rsph" / "jet_front.csv");
    int lines = 0;
    for (std::string l; std::getline(csv, l);) ++lines;
    CHECK(lines == 7);  // header + 6 output times
    // summary.json of the continued run: the whole run's counters, fronts and stage times
    std::ifstream sj(dir / "rsph" / "summary.json");
    const auto j = nlohmann::json::parse(sj);
    CHECK(j.at("status") == "ok");
    CHECK(j.at("build_id").get<std::string>().find_first_not_of("0123456789abcdef") == std::string::npos);  // rsph's build
    CHECK(j.at("time").get<double>() == doctest::Approx(0.05));
    CHECK(j.at("steps").get<int>() > 0);
    CHECK(j.at("particle_updates_per_second").get<double>() > 0.0);
    CHECK(j.at("wall_seconds_total").get<double>() >= j.at("wall_seconds").get<double>());
    const auto& parts = j.at("particles");
    CHECK(parts.at("max").get<std::size_t>() >= parts.at("final").get<std::size_t>());
    CHECK(parts.at("injected").get<std::size_t>() > 0);
    for (const char* stage : {"neighbours", "density", "pairs", "timestep", "pair_forces", "integrate", "boundaries"})
        CHECK(j.at("stage_seconds").at(stage).get<double>() >= 0.0);
    const auto& front = j.at("jet_front");
    REQUIRE(front.size() == 6);
    for (const auto& f : front) {
        // jet and ambient gas have the same state here, so v_j / (1 + sqrt(rho_a / rho_j)) = v_j / 2
        CHECK(f.at("estimate").get<double>() == doctest::Approx(250.0 * f.at("time").get<double>()));
        CHECK(f.at("front").get<double>() >= 0.0);
    }
    CHECK(front.back().at("front").get<double>() > 0.0);
    const std::string done = comparison_status(dir);
    CAPTURE(done);
    CHECK(done.find("rsph      done: t = 0.05 s") != std::string::npos);
    CHECK(done.find("| t [s] | rsph |") != std::string::npos);  // the fronts so far, one row per output time
    CHECK(done.find("| 0.05 | ") != std::string::npos);
    // once more: the run is at t_end already, which it says in one line, and nothing is rewritten
    const auto summary_before = j;
    const std::string again = bin + " run " + kase + keys + " --restart " + (dir / "rsph").string() + " > " +
                              (dir / "log3").string() + " 2>&1";
    CHECK(std::system(again.c_str()) == 0);
    std::ifstream log3(dir / "log3");
    const std::string said(std::istreambuf_iterator<char>(log3), {});
    CHECK(said == "rsph: " + (dir / "rsph").string() + ": the run there already reached t_end = 0.05 (checkpoint.bin); "
                                                       "nothing to do\n");
    std::ifstream sj2(dir / "rsph" / "summary.json");
    CHECK(nlohmann::json::parse(sj2) == summary_before);
    // a record of an earlier stage (no checkpoint) seen against a later end time
    fs::remove(dir / "rsph" / "checkpoint.bin");
    const std::string staged = comparison_status(dir, "0.1");
    CAPTURE(staged);
    CHECK(staged.find("rsph      stopped at t = 0.05 s") != std::string::npos);
    CHECK(staged.find("not yet run to t = 0.1 s") != std::string::npos);
    fs::remove_all(dir);
}
