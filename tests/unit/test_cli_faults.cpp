// Faults during a run, on the real `rsph` binary: a write that fails (a file-size limit, or a full
// tmpfs where the suite runs as root) stops the run with one line naming the file and the
// system's reason, records the failure in summary.json where it still fits, leaves nothing
// half-written under a final name, and `--restart` once there is room again finishes the run
// bitwise as the run that never failed; a second run into a folder another run is writing is
// refused (exit 2) naming the holder, and the first finishes untouched; a failure before the
// first snapshot does not claim that one was kept.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkpoint_files.hpp"  // ScratchDir, file_bytes, same_run
#include "io/snapshot.hpp"

namespace fs = std::filesystem;
using rsph::test::file_bytes;

namespace {

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream is(s);
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
}

// `rsph ARGS...` as a child process, stdout and stderr to `log`.out/.err. With a file-size limit
// (bytes) a write past it fails with EFBIG, SIGXFSZ being ignored as a test harness must (by
// default the signal kills the writer).
pid_t start_rsph(const std::vector<std::string>& args, const fs::path& log, std::optional<rlim_t> file_size_limit = {}) {
    std::vector<std::string> argv_s{RSPH_BINARY};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string out = log.string() + ".out", err = log.string() + ".err";
    const pid_t pid = ::fork();
    if (pid == 0) {  // only async-signal-safe calls until exec
        const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0) ::_exit(126);
        if (file_size_limit) {
            const rlimit lim{*file_size_limit, *file_size_limit};
            ::signal(SIGXFSZ, SIG_IGN);
            if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(126);
        }
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    REQUIRE(pid > 0);
    return pid;
}

struct Result {
    int code = -1;  // exit code, or -signal
    std::string out, err;
};

Result finish(pid_t pid, const fs::path& log) {
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    r.out = file_bytes(log.string() + ".out");
    r.err = file_bytes(log.string() + ".err");
    return r;
}

Result run_rsph(const std::vector<std::string>& args, const fs::path& log, std::optional<rlim_t> file_size_limit = {}) {
    return finish(start_rsph(args, log, file_size_limit), log);
}

// Pauses the run `pid` (SIGSTOP) as soon as its first checkpoint is in `dir`.
void stop_after_first_checkpoint(pid_t pid, const fs::path& dir) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(dir / "checkpoint.bin") && ::waitpid(pid, nullptr, WNOHANG) == 0 &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(::kill(pid, SIGSTOP) == 0);
    REQUIRE(fs::exists(dir / "checkpoint.bin"));
}

// A small Test 1 (40 particles): every 0.002 an output, every 0.005 a checkpoint, to t = 0.02.
const std::string tube = R"(case: shock_tube
left:  {rho: 1.0, p: 1.0, v: 0}
right: {rho: 0.25, p: 0.1795, v: 0}
x_min: -0.4
x_max: 0.4
mass: 0.02
t_end: 0.02
output.interval: 0.002
checkpoint.interval: 0.005
)";

// `text` with `from` (which it must hold) replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

// The same tube with 800 particles, about a second to t = 0.25 on one thread (2,700 steps).
std::string slow_tube() {
    return replaced(replaced(tube, "mass: 0.02\nt_end: 0.02\n", "mass: 0.001\nt_end: 0.25\n"),
                    "output.interval: 0.002\ncheckpoint.interval: 0.005\n",
                    "output.interval: 0.05\ncheckpoint.interval: 0.03\n");
}

fs::path write_case(const fs::path& dir, const std::string& text) {
    const fs::path f = dir / "tube.yaml";
    std::ofstream(f) << text;
    return f;
}

std::vector<std::string> run_args(const fs::path& kase, const fs::path& out) {
    return {"run", kase.string(), "--out", out.string(), "--quiet", "--threads", "1"};
}

std::vector<std::string> files_in(const fs::path& dir) {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
}

std::vector<std::string> snapshots_in(const fs::path& dir) {
    std::vector<std::string> v;
    for (const auto& n : files_in(dir))
        if (n.starts_with("snapshot_") && n.ends_with(".h5")) v.push_back(n);
    return v;
}

// Nothing half-written under a final name: no .tmp left, and every snapshot reads back whole.
void check_complete_files(const fs::path& dir) {
    for (const auto& n : files_in(dir)) {
        CAPTURE(n);
        CHECK(n.find(".tmp") == std::string::npos);
    }
    for (const auto& n : snapshots_in(dir)) {
        CAPTURE(n);
        CHECK_NOTHROW(rsph::io::read_snapshot(dir / n));
    }
}

// The stderr of a failed write: one line, "rsph: error: FILE: REASON".
void check_write_failure(const Result& r, const fs::path& file, const std::string& reason) {
    CAPTURE(r.err);
    CHECK(r.code == 1);
    const auto lines = lines_of(r.err);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].rfind("rsph: error: " + file.string() + ": " + reason, 0) == 0);
}

nlohmann::json summary_of(const fs::path& dir) { return nlohmann::json::parse(file_bytes(dir / "summary.json")); }

// `rsph run --restart RUN` finishes the stopped run, bitwise as the run `ref` that never stopped
// (bench/compare_snapshots.py: every snapshot's datasets and header, the summary's results).
void check_restart_finishes(const fs::path& kase, const fs::path& run, const fs::path& ref, const fs::path& log) {
    const Result resumed = run_rsph({"run", kase.string(), "--restart", run.string(), "--quiet", "--threads", "1"}, log);
    CAPTURE(resumed.err);
    REQUIRE(resumed.code == 0);
    check_complete_files(run);
    CHECK(rsph::test::same_run(ref, run));
}

}  // namespace

TEST_CASE("cli faults: a write past a file-size limit stops the run with one line; --restart finishes it bitwise") {
    rsph::test::ScratchDir t("test_faults");
    const fs::path kase = write_case(t.path, tube);
    const fs::path ref = t.path / "ref", run = t.path / "run";
    REQUIRE(run_rsph(run_args(kase, ref), t.path / "ref").code == 0);
    // a limit between a snapshot's size and the final index's: the index grows by one entry per
    // snapshot and passes it part-way, after the first checkpoints
    const auto snapshot = fs::file_size(ref / "snapshot_0000.h5"), index = fs::file_size(ref / "snapshots.xmf");
    REQUIRE(snapshot + 4096 < index);
    const Result failed = run_rsph(run_args(kase, run), t.path / "run", (snapshot + index) / 2);
    check_write_failure(failed, run / "snapshots.xmf", "File too large");
    check_complete_files(run);
    CHECK(fs::exists(run / "checkpoint.bin"));
    const auto summary = summary_of(run);
    CHECK(summary.at("status") == "failed");
    CHECK(summary.at("failure") == (run / "snapshots.xmf").string() + ": File too large");
    CHECK(summary.at("time").get<double>() < 0.02);
    // room again: the run continues from its checkpoint to the end, as if never stopped
    check_restart_finishes(kase, run, ref, t.path / "resumed");
    CHECK(file_bytes(ref / "exact.csv") == file_bytes(run / "exact.csv"));
}

TEST_CASE("cli faults: each output's write failure names it; summary.json records it, or the message says why not") {
    rsph::test::ScratchDir t("test_faults");
    const fs::path kase = write_case(t.path, tube);
    SUBCASE("the first snapshot (no room for summary.json either)") {
        const fs::path out = t.path / "out";
        const Result r = run_rsph(run_args(kase, out), t.path / "log", 1024);
        check_write_failure(r, out / "snapshot_0000.h5",
                            "File too large; summary.json could not be written either: File too large");
        check_complete_files(out);
        CHECK(snapshots_in(out).empty());
        CHECK_FALSE(fs::exists(out / "summary.json"));
    }
    SUBCASE("the first snapshot, recorded in summary.json") {
        const fs::path out = t.path / "out";
        const Result r = run_rsph(run_args(kase, out), t.path / "log", 8192);
        check_write_failure(r, out / "snapshot_0000.h5", "File too large");
        CHECK(lines_of(r.err).at(0).size() == ("rsph: error: " + (out / "snapshot_0000.h5").string() + ": File too large").size());
        check_complete_files(out);
        CHECK(snapshots_in(out).empty());
        const auto summary = summary_of(out);
        CHECK(summary.at("status") == "failed");
        CHECK(summary.at("failure") == (out / "snapshot_0000.h5").string() + ": File too large");
        CHECK(summary.at("steps") == 0);
    }
    SUBCASE("the exact solution's table, the last output but summary.json") {
        const fs::path out = t.path / "out";
        const Result r = run_rsph(run_args(kase, out), t.path / "log", 65536);
        check_write_failure(r, out / "exact.csv", "File too large");
        check_complete_files(out);
        CHECK(snapshots_in(out).size() == 11);
        CHECK_FALSE(fs::exists(out / "exact.csv"));
        const auto summary = summary_of(out);
        CHECK(summary.at("status") == "failed");
        CHECK(summary.at("failure") == (out / "exact.csv").string() + ": File too large");
        CHECK(summary.at("time").get<double>() == 0.02);
    }
    SUBCASE("a checkpoint") {
        // 1600 particles: the checkpoint, which holds every array of every particle, outgrows a
        // snapshot; a limit between the two
        const fs::path kase_big = write_case(t.path, replaced(tube, "mass: 0.02\nt_end: 0.02\n", "mass: 0.0005\nt_end: 0.005\n"));
        const fs::path ref = t.path / "ref", out = t.path / "out";
        REQUIRE(run_rsph(run_args(kase_big, ref), t.path / "ref").code == 0);
        const auto snapshot = fs::file_size(ref / "snapshot_0000.h5"), checkpoint = fs::file_size(ref / "checkpoint.bin");
        REQUIRE(snapshot + 512 < checkpoint);
        const Result r = run_rsph(run_args(kase_big, out), t.path / "log", (snapshot + checkpoint) / 2);
        CAPTURE(r.err);
        CHECK(r.code == 1);
        REQUIRE(lines_of(r.err).size() == 1);
        CHECK(r.err.rfind("rsph: error: " + (out / "checkpoint").string(), 0) == 0);
        CHECK(r.err.find(": File too large\n") != std::string::npos);
        check_complete_files(out);
        CHECK_FALSE(fs::exists(out / "checkpoint.bin"));
        const auto summary = summary_of(out);
        CHECK(summary.at("status") == "failed");
        CHECK(r.err == "rsph: error: " + summary.at("failure").get<std::string>() + "\n");
    }
}

// A tmpfs that fills while the run is paused (SIGSTOP) after its first checkpoint: the disk is
// really full (ENOSPC) at the run's next write, and then has room again. Mounting needs root
// (CAP_SYS_ADMIN); elsewhere the file-size limit above covers the same paths.
TEST_CASE("cli faults: a disk that fills during the run stops it with one line; with room again --restart finishes it bitwise") {
    rsph::test::ScratchDir t("test_faults");
    const fs::path mnt = t.path / "mnt";
    fs::create_directories(mnt);
    if (::geteuid() != 0 || ::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=8m") != 0) {
        MESSAGE("skipped: mounting a small tmpfs needs root (CAP_SYS_ADMIN): " << std::strerror(errno));
        return;
    }
    struct Unmount {
        fs::path p;
        ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
    } unmount{mnt};
    const std::string text = replaced(slow_tube(), "t_end: 0.25", "t_end: 0.1");
    const fs::path kase = write_case(t.path, text);
    const fs::path ref = t.path / "ref", run = mnt / "run";
    REQUIRE(run_rsph(run_args(kase, ref), t.path / "ref").code == 0);

    const pid_t pid = start_rsph(run_args(kase, run), t.path / "run");
    stop_after_first_checkpoint(pid, run);
    {  // every block but 16 KiB: less than the next snapshot (60 KB), more than summary.json
        const int fd = ::open((mnt / "filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        REQUIRE(fd >= 0);
        const std::vector<char> block(1 << 16, 'x');
        while (::write(fd, block.data(), block.size()) > 0) {
        }
        CHECK(errno == ENOSPC);
        REQUIRE(::ftruncate(fd, ::lseek(fd, 0, SEEK_END) - 16384) == 0);
        ::close(fd);
    }
    REQUIRE(::kill(pid, SIGCONT) == 0);
    const Result failed = finish(pid, t.path / "run");
    // the next output, t = 0.05; the snapshot's partial file is removed, which makes room for the
    // summary
    check_write_failure(failed, run / "snapshot_0001.h5", "No space left on device");
    CHECK(failed.err == "rsph: error: " + (run / "snapshot_0001.h5").string() + ": No space left on device\n");
    check_complete_files(run);
    CHECK(snapshots_in(run) == std::vector<std::string>{"snapshot_0000.h5"});
    const auto summary = summary_of(run);
    CHECK(summary.at("status") == "failed");
    CHECK(summary.at("failure") == (run / "snapshot_0001.h5").string() + ": No space left on device");
    fs::remove(mnt / "filler");
    check_restart_finishes(kase, run, ref, t.path / "resumed");
}

TEST_CASE("cli faults: a second run into a folder that a run is writing is refused, the first finishes untouched") {
    rsph::test::ScratchDir t("test_faults");
    const fs::path kase = write_case(t.path, slow_tube());
    const fs::path out = t.path / "out";
    const pid_t first = start_rsph(run_args(kase, out), t.path / "first");
    // held still while the others try, so that it cannot finish first on a loaded machine
    stop_after_first_checkpoint(first, out);
    struct stat before {};
    REQUIRE(::stat((out / "snapshot_0000.h5").c_str(), &before) == 0);
    const std::string holder = "pid " + std::to_string(first) + " on host ";
    const std::vector<std::string> restart{"run", kase.string(), "--restart", out.string(), "--quiet", "--threads", "1"};
    for (const auto& args : {run_args(kase, out), restart}) {
        CAPTURE(args[2]);
        const Result second = run_rsph(args, t.path / "second");
        CAPTURE(second.err);
        CHECK(second.code == 2);
        const auto lines = lines_of(second.err);
        REQUIRE(lines.size() == 1);
        CHECK(lines[0].rfind("rsph: error: " + out.string() + ": another run is writing into this folder (", 0) == 0);
        CHECK(lines[0].find(holder) != std::string::npos);
        CHECK(second.out.empty());
    }
    REQUIRE(::kill(first, SIGCONT) == 0);
    const Result r = finish(first, t.path / "first");
    CAPTURE(r.err);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    struct stat after {};
    REQUIRE(::stat((out / "snapshot_0000.h5").c_str(), &after) == 0);
    CHECK(after.st_ino == before.st_ino);  // the first run's own file, never rewritten
    CHECK(snapshots_in(out).size() == 6);  // t = 0, 0.05, ..., 0.25
    check_complete_files(out);
    CHECK(summary_of(out).at("status") == "ok");
    // the lock file stays, naming the finished run, and blocks nobody
    CHECK(file_bytes(out / ".rsph.lock").rfind(std::to_string(first) + " ", 0) == 0);
    auto again = run_args(kase, out);
    again.insert(again.end(), {"--set", "t_end=0.01"});
    const Result next = run_rsph(again, t.path / "next");
    CAPTURE(next.err);
    CHECK(next.code == 0);
    CHECK(snapshots_in(out).size() == 2);
}

TEST_CASE("cli faults: a run that fails before its first snapshot says that none was written") {
    rsph::test::ScratchDir t("test_faults");
    // p = 1e308 makes e = p / ((gamma - 1) rho) overflow: the initial state is non-physical (and
    // its time step absurd: limits.max_steps is raised so that the run gets as far as trying)
    const fs::path kase = write_case(t.path, replaced(tube, "p: 1.0,", "p: 1.0e308,"));
    const fs::path out = t.path / "out";
    auto args = run_args(kase, out);
    args.insert(args.end(), {"--set", "limits.max_steps=1e300"});
    const Result r = run_rsph(args, t.path / "log");
    CAPTURE(r.err);
    CHECK(r.code == 3);
    const auto lines = lines_of(r.err);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0].find("state turned non-physical at step 0") != std::string::npos);
    CHECK(lines[1] == "rsph: no snapshot was written to " + out.string());
    CHECK(snapshots_in(out).empty());
}
