// The output folder's lock (io/folder_lock.hpp): one holder at a time, the refusal naming the
// folder and the holder's PID, a lock file without a live holder (a finished or killed run's)
// blocking nobody, and open_run_output refusing a held folder before it removes anything.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "checkpoint_files.hpp"  // ScratchDir, file_bytes
#include "io/folder_lock.hpp"
#include "io/run_output.hpp"

namespace fs = std::filesystem;
using rsph::test::file_bytes;
using rsph::io::FolderBusy;
using rsph::io::FolderLock;

namespace {

// The message of the FolderBusy that locking `dir` throws ("" if it does not).
std::string refusal(const fs::path& dir) {
    try {
        FolderLock again(dir);
    } catch (const FolderBusy& e) {
        return e.what();
    }
    return "";
}

// A child process that locks `dir`'s lock file the way rsph does and then waits to be killed.
pid_t child_holding(const fs::path& dir) {
    const std::string file = (dir / FolderLock::file_name).string();
    int ready[2];
    REQUIRE(::pipe(ready) == 0);
    const pid_t pid = ::fork();
    if (pid == 0) {  // only async-signal-safe calls until _exit
        const int fd = ::open(file.c_str(), O_RDWR | O_CREAT, 0666);
        const char ok = fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0 ? '1' : '0';
        [[maybe_unused]] const ssize_t n = ::write(ready[1], &ok, 1);
        for (;;) ::pause();
    }
    ::close(ready[1]);
    char ok = '0';
    REQUIRE(::read(ready[0], &ok, 1) == 1);
    ::close(ready[0]);
    REQUIRE(ok == '1');
    return pid;
}

}  // namespace

TEST_CASE("folder lock: one holder at a time; the refusal names the folder and the holder") {
    rsph::test::ScratchDir t("test_lock");
    {
        FolderLock lock(t.path);
        CHECK(lock.held());
        // the lock file names its holder: this process, on this host
        const std::string text = file_bytes(t.path / FolderLock::file_name);
        CHECK(text.rfind(std::to_string(::getpid()) + " ", 0) == 0);
        const std::string msg = refusal(t.path);
        CAPTURE(msg);
        CHECK(msg.rfind(t.path.string() + ": another run is writing into this folder", 0) == 0);
        CHECK(msg.find("pid " + std::to_string(::getpid()) + " on host ") != std::string::npos);
        CHECK(msg.find('\n') == std::string::npos);
        // moved, it is still held; released, the next one gets it
        FolderLock moved = std::move(lock);
        CHECK_FALSE(lock.held());
        CHECK(moved.held());
        CHECK_FALSE(refusal(t.path).empty());
        moved.release();
        CHECK(refusal(t.path).empty());
    }
    CHECK(refusal(t.path).empty());
    CHECK(fs::exists(t.path / FolderLock::file_name));  // the file stays, the lock does not
}

TEST_CASE("folder lock: a lock file without a live holder blocks nobody") {
    rsph::test::ScratchDir t("test_lock");
    SUBCASE("left by a run on another machine, or long dead") {
        std::ofstream(t.path / FolderLock::file_name) << "4194304 elsewhere\n";
        FolderLock lock(t.path);
        CHECK(lock.held());
        CHECK(file_bytes(t.path / FolderLock::file_name).rfind(std::to_string(::getpid()) + " ", 0) == 0);
    }
    SUBCASE("held by a process that is then killed with SIGKILL") {
        const pid_t pid = child_holding(t.path);
        const std::string msg = refusal(t.path);
        CAPTURE(msg);
        CHECK(msg.find("another run is writing into this folder") != std::string::npos);
        ::kill(pid, SIGKILL);
        int status = 0;
        REQUIRE(::waitpid(pid, &status, 0) == pid);
        FolderLock lock(t.path);
        CHECK(lock.held());
    }
}

TEST_CASE("folder lock: open_run_output refuses a held folder and removes nothing") {
    rsph::test::ScratchDir t("test_lock");
    for (const char* f : {"snapshot_0000.h5", "summary.json", "checkpoint.bin"}) std::ofstream(t.path / f) << "first run";
    const pid_t pid = child_holding(t.path);
    CHECK_THROWS_AS(rsph::io::open_run_output(t.path, nlohmann::json::array(), false), FolderBusy);
    for (const char* f : {"snapshot_0000.h5", "summary.json", "checkpoint.bin"}) CHECK(file_bytes(t.path / f) == "first run");
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    {
        const auto out = rsph::io::open_run_output(t.path, nlohmann::json::array(), false);
        CHECK_FALSE(fs::exists(t.path / "snapshot_0000.h5"));  // now the folder is this run's
        CHECK_FALSE(refusal(t.path).empty());                  // and held while `out` lives
    }
    CHECK(refusal(t.path).empty());
}
