// Output files written whole or not at all (io/atomic_file.hpp) and the summary a failed write
// still leaves (io/run_output.hpp write_summary): every failure one WriteError, "FILE: REASON" with
// the system's reason, and no FILE.tmp left behind.
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "checkpoint_files.hpp"  // ScratchDir, file_bytes
#include "io/atomic_file.hpp"
#include "io/run_output.hpp"

namespace fs = std::filesystem;
using rsph::test::file_bytes;
using rsph::io::AtomicFile;
using rsph::io::WriteError;

namespace {

// The WriteError that `f` throws ("" if none).
template <class F>
std::string write_error(F&& f) {
    try {
        f();
    } catch (const WriteError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("atomic file: the final name holds the old file or the whole new one, never a part") {
    rsph::test::ScratchDir t("test_atomic");
    const fs::path file = t.path / "a.txt";
    rsph::io::write_text_atomic(file, "old");
    {
        AtomicFile f(file);
        f.write("new, ");
        f.write("unfinished");
        CHECK(fs::exists(t.path / "a.txt.tmp"));
        CHECK(file_bytes(file) == "old");
    }  // dropped before commit (an exception on the way)
    CHECK(file_bytes(file) == "old");
    CHECK_FALSE(fs::exists(t.path / "a.txt.tmp"));
    std::ofstream(t.path / "a.txt.tmp") << "a killed run's leftover";
    rsph::io::write_text_atomic(file, "new");
    CHECK(file_bytes(file) == "new");
    CHECK_FALSE(fs::exists(t.path / "a.txt.tmp"));
}

TEST_CASE("atomic file: a failure names the file and the system's reason, and leaves no .tmp") {
    rsph::test::ScratchDir t("test_atomic");
    SUBCASE("a folder that does not exist") {
        const fs::path file = t.path / "missing" / "a.txt";
        CHECK(write_error([&] { rsph::io::write_text_atomic(file, "x"); }) ==
              file.string() + ": No such file or directory");
    }
    SUBCASE("a full device: the temporary file on /dev/full") {
        const fs::path file = t.path / "a.txt";
        fs::create_symlink("/dev/full", t.path / "a.txt.tmp");
        CHECK(write_error([&] { rsph::io::write_text_atomic(file, "x"); }) == file.string() + ": No space left on device");
        CHECK_FALSE(fs::exists(file));
        CHECK(fs::is_empty(t.path));
    }
    SUBCASE("a final name that cannot be replaced") {
        const fs::path file = t.path / "a.txt";
        fs::create_directories(file / "occupied");
        CHECK(write_error([&] { rsph::io::write_text_atomic(file, "x"); }) == file.string() + ": Is a directory");
        CHECK_FALSE(fs::exists(t.path / "a.txt.tmp"));
    }
}

TEST_CASE("write_summary: a write failure is recorded, then thrown; a summary that cannot be written says so") {
    rsph::test::ScratchDir t("test_atomic");
    const fs::path summary = t.path / "summary.json";
    const WriteError full(t.path / "snapshot_0003.h5", "No space left on device");
    SUBCASE("room for the summary") {
        CHECK(write_error([&] {
                  rsph::io::write_summary(summary, {{"status", "failed"}, {"failure", full.what()}}, full);
              }) == full.what());
        CHECK(nlohmann::json::parse(file_bytes(summary)).at("failure") == full.what());
    }
    SUBCASE("no room for it either") {
        const fs::path nowhere = t.path / "gone" / "summary.json";
        CHECK(write_error([&] { rsph::io::write_summary(nowhere, {{"status", "failed"}}, full); }) ==
              std::string(full.what()) + "; summary.json could not be written either: No such file or directory");
    }
    SUBCASE("a run that failed otherwise, and no room for its summary") {
        const fs::path nowhere = t.path / "gone" / "summary.json";
        CHECK(write_error([&] {
                  rsph::io::write_summary(nowhere, {{"status", "failed"}, {"failure", "state turned non-physical"}}, {});
              }) == nowhere.string() + ": No such file or directory (it would have recorded that the run failed: "
                                       "state turned non-physical)");
    }
    SUBCASE("a run that went well") {
        rsph::io::write_summary(summary, {{"status", "ok"}}, {});
        CHECK(nlohmann::json::parse(file_bytes(summary)).at("status") == "ok");
    }
}
