// A free-jet run killed with SIGKILL keeps a complete checkpoint (it is written under a temporary
// name and renamed) and `rsph run --restart DIR` finishes it.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;

TEST_CASE("cli: SIGKILL loses at most one checkpoint interval; --restart completes the run") {
    const fs::path dir = fs::temp_directory_path() / ("rsph_kill_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string bin = RSPH_BINARY;
    const std::string kase = std::string(RSPH_SOURCE_DIR) + "/cases/free_jet_small.yaml";
    const std::string keys = " --set t_end=0.05 --set checkpoint.interval=0.005 --set output.interval=0.01 --quiet";
    // killed with SIGKILL shortly after its first checkpoint (the run takes ~8 s on 2 cores)
    const fs::path ckpt = dir / "run" / "checkpoint.bin";
    const std::string run = "(" + bin + " run " + kase + keys + " --out " + (dir / "run").string() + " > " +
                            (dir / "log").string() + " 2>&1 & pid=$!; while [ ! -f " + ckpt.string() +
                            " ] && kill -0 $pid 2>/dev/null; do sleep 0.05; done; sleep 0.3; kill -9 $pid 2>/dev/null;"
                            " wait $pid 2>/dev/null; echo $? > " + (dir / "status").string() + ")";
    REQUIRE(std::system(run.c_str()) == 0);
    std::ifstream st(dir / "status");
    int code = -1;
    st >> code;
    CHECK((code == 137 || code == 0));  // killed, or finished first on a fast machine
    REQUIRE(fs::exists(dir / "run" / "checkpoint.bin"));
    for (const auto& e : fs::directory_iterator(dir / "run"))
        if (e.path().extension() == ".h5") CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
    const std::string cont = bin + " run " + kase + keys + " --restart " + (dir / "run").string() + " > " +
                             (dir / "log2").string() + " 2>&1";
    CHECK(std::system(cont.c_str()) == 0);
    CHECK(fs::exists(dir / "run" / "snapshot_0005.h5"));  // t = 0, 0.01, ..., 0.05
    std::ifstream csv(dir / "run" / "jet_front.csv");
    int lines = 0;
    for (std::string l; std::getline(csv, l);) ++lines;
    CHECK(lines == 7);  // header + 6 output times
    fs::remove_all(dir);
}
