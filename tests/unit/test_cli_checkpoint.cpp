// `rsph run --restart` on tiny shock tubes (Test 1 at mass 0.02, 25 fluid particles, a checkpoint
// every 0.005): a continued run ends with the straight run's snapshots and summary results
// (bench/compare_snapshots.py, neighbour rebuilds included); a run already at t_end is left as it
// is; each kind of damaged checkpoint is refused with one line naming the file and what is wrong,
// exit 2, the folder byte for byte as it was; a damaged newest checkpoint falls back to
// checkpoint.prev.bin with a note, and the run still ends bitwise as the straight one.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkpoint_files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using rsph::test::file_bytes;
using rsph::test::put_bytes;
using rsph::test::same_run;

namespace {

struct Exit {
    int code = -1;
    std::string out, err;
};

// `rsph run` of the tiny tube with more arguments; stdout and stderr go through files in `logs`,
// outside the run folder.
Exit tube(const fs::path& logs, const std::string& more) {
    const std::string cmd = std::string("'" RSPH_BINARY "' run '" RSPH_SOURCE_DIR "/cases/shock_tube_test1.yaml' --quiet") +
                            " --set mass=0.02 --set checkpoint.interval=0.005 --set output.interval=0.005 " + more +
                            " > '" + (logs / "out").string() + "' 2> '" + (logs / "err").string() + "'";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, file_bytes(logs / "out"), file_bytes(logs / "err")};
}

Exit fresh(const fs::path& logs, const fs::path& dir, const std::string& t_end) {
    return tube(logs, "--set t_end=" + t_end + " --out '" + dir.string() + "'");
}

Exit restart(const fs::path& logs, const fs::path& dir, const std::string& t_end = "0.02") {
    return tube(logs, "--set t_end=" + t_end + " --restart '" + dir.string() + "'");
}

// Every file of the folder, by name, with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = file_bytes(e.path());
    return files;
}

json summary(const fs::path& dir) { return json::parse(file_bytes(dir / "summary.json")); }

void flip_bit(const fs::path& file, const char* array, std::size_t i) {
    std::string b = file_bytes(file);
    b[rsph::test::array_offset<1>(b, array, i) + 3] ^= 0x04;
    put_bytes(file, b);
}

}  // namespace

TEST_CASE("cli checkpoint: a continued run ends with the straight run's snapshots and summary results") {
    rsph::test::ScratchDir tmp("cli_checkpoint");
    const fs::path straight = tmp.path / "straight", continued = tmp.path / "continued";
    REQUIRE(fresh(tmp.path, straight, "0.02").code == 0);
    REQUIRE(fresh(tmp.path, continued, "0.01").code == 0);
    const Exit r = restart(tmp.path, continued);
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    CHECK(same_run(straight, continued));  // the summary's results too, neighbour_rebuilds among them
    const json a = summary(straight), b = summary(continued);
    CHECK(a.at("neighbour_rebuilds") == b.at("neighbour_rebuilds"));
    CHECK(a.at("density_iteration") == b.at("density_iteration"));

    // at t_end already: said in one line, nothing touched
    const auto before = contents(continued);
    const Exit again = restart(tmp.path, continued);
    CHECK(again.code == 0);
    CHECK(again.out == "rsph: " + continued.string() + ": the run there already reached t_end = 0.02 (checkpoint.bin); "
                                                       "nothing to do\n");
    CHECK(again.err.empty());
    const Exit shorter = restart(tmp.path, continued, "0.015");
    CHECK(shorter.code == 2);
    CHECK(shorter.err == "rsph: error: " + (continued / "checkpoint.bin").string() +
                             ": it is at t = 0.02, beyond this run's t_end = 0.015\n");
    CHECK(contents(continued) == before);
}

TEST_CASE("cli checkpoint: each kind of damage is refused, naming the file and the reason; the folder is untouched") {
    rsph::test::ScratchDir tmp("cli_checkpoint");
    const fs::path base = tmp.path / "base";
    REQUIRE(fresh(tmp.path, base, "0.005").code == 0);  // one checkpoint only: nothing to fall back to
    REQUIRE(!fs::exists(base / "checkpoint.prev.bin"));
    const std::size_t n = json::parse(rsph::test::split_checkpoint(file_bytes(base / "checkpoint.bin")).header)
                              .at("particles")
                              .get<std::size_t>();
    using Damage = std::function<void(const fs::path&)>;
    auto header = [](std::function<void(json&)> edit) -> Damage {
        return [edit](const fs::path& f) { rsph::test::reseal_header(f, edit); };
    };
    auto forged = [](std::function<void(rsph::Particles<1>&, json&)> edit) -> Damage {
        return [edit](const fs::path& f) { rsph::test::rewrite_checkpoint<1>(f, edit); };
    };
    const std::string per = std::to_string(13 * 8 + 1 + 4) + " bytes each";  // 1D particle
    const std::vector<std::tuple<const char*, Damage, std::string>> damages{
        {"a flipped bit in a density", [](const fs::path& f) { flip_bit(f, "rho", 4); },
         "particle array 'rho' does not match its checksum (the file is damaged)"},
        {"a flipped bit in a position", [](const fs::path& f) { flip_bit(f, "x", 9); },
         "particle array 'x' does not match its checksum (the file is damaged)"},
        {"every kind 0xff",
         forged([](rsph::Particles<1>& p, json&) { p.kind.assign(p.size(), static_cast<rsph::ParticleKind>(0xff)); }),
         "): kind 255 is none of fluid, boundary, inlet, wall, outlet (0-4)"},
        {"duplicated IDs", forged([](rsph::Particles<1>& p, json&) { p.id[5] = p.id[2]; }),
         "): its id is also that of particle 2 (IDs must be unique)"},
        {"a negative dt", forged([](rsph::Particles<1>&, json& h) { h["dt"] = -1e-3; }),
         "its time step dt = -0.001 is not positive"},
        {"extra trailing bytes", [](const fs::path& f) { put_bytes(f, file_bytes(f) + std::string(3, '\0')); },
         "3 bytes after its last particle array"},
        {"a time beyond t_end", forged([](rsph::Particles<1>&, json& h) { h["time"] = 0.03; }),
         "it is at t = 0.03, beyond this run's t_end = 0.02"},
        {"a wrong particle count", header([n](json& h) { h["particles"] = n + 1; }),
         "its header's " + std::to_string(n + 1) + " particles need " + per},
        {"a truncated file",
         [](const fs::path& f) {
             const std::string b = file_bytes(f);
             put_bytes(f, b.substr(0, b.size() - 100));
         },
         "particles need " + per + ", more than the "},
        {"a header of invalid JSON",
         [](const fs::path& f) {
             const auto parts = rsph::test::split_checkpoint(file_bytes(f));
             put_bytes(f, rsph::test::join_checkpoint("{\"time\": 0.005,, }", parts.arrays));
         },
         "header is not valid JSON (at byte 16 of 18)"},
        {"a header field of the wrong type", forged([](rsph::Particles<1>&, json& h) { h["dt"] = "0.001"; }),
         "header field 'dt' is a string, not a number"},
        {"an absurd header length",
         [](const fs::path& f) {
             std::string b = file_bytes(f);
             const std::uint64_t huge = std::uint64_t{1} << 62;
             std::memcpy(b.data() + 8, &huge, sizeof huge);
             put_bytes(f, b);
         },
         "its header length 4611686018427387904 bytes is over the limit of 16 MiB"},
        {"an absurd particle count", header([](json& h) { h["particles"] = std::uint64_t{1} << 62; }),
         "its header's 4611686018427387904 particles need " + per},
    };
    int k = 0;
    for (const auto& [what, damage, reason] : damages) {
        CAPTURE(what);
        const fs::path dir = tmp.path / ("damaged_" + std::to_string(k++));
        fs::copy(base, dir);
        damage(dir / "checkpoint.bin");
        const auto before = contents(dir);
        const Exit r = restart(tmp.path, dir);
        CHECK(r.code == 2);
        CHECK(r.err.starts_with("rsph: error: " + (dir / "checkpoint.bin").string() + ": "));
        CHECK(r.err.find(reason) != std::string::npos);
        CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
        CHECK(r.out.empty());
        CHECK(contents(dir) == before);
    }
}

TEST_CASE("cli checkpoint: a damaged newest checkpoint falls back to the previous one, still bitwise the straight run") {
    rsph::test::ScratchDir tmp("cli_checkpoint");
    const fs::path straight = tmp.path / "straight";
    REQUIRE(fresh(tmp.path, straight, "0.02").code == 0);
    auto two_checkpoints = [&](const char* name) {  // checkpoint.bin at t = 0.01, checkpoint.prev.bin at 0.005
        const fs::path dir = tmp.path / name;
        REQUIRE(fresh(tmp.path, dir, "0.01").code == 0);
        REQUIRE(fs::exists(dir / "checkpoint.prev.bin"));
        return dir;
    };
    const std::string tail = "; continuing from ";

    const fs::path damaged = two_checkpoints("damaged");
    flip_bit(damaged / "checkpoint.bin", "rho", 4);
    Exit r = restart(tmp.path, damaged);
    CHECK(r.code == 0);
    CHECK(r.err == "rsph: note: " + (damaged / "checkpoint.bin").string() +
                       ": particle array 'rho' does not match its checksum (the file is damaged)" + tail +
                       (damaged / "checkpoint.prev.bin").string() + " (t = 0.005)\n");
    CHECK(same_run(straight, damaged));

    // killed between the two renames of a checkpoint's rotation: no checkpoint.bin
    const fs::path missing = two_checkpoints("missing");
    fs::remove(missing / "checkpoint.bin");
    r = restart(tmp.path, missing);
    CHECK(r.code == 0);
    CHECK(r.err == "rsph: note: " + (missing / "checkpoint.bin").string() + ": missing" + tail +
                       (missing / "checkpoint.prev.bin").string() + " (t = 0.005)\n");
    CHECK(same_run(straight, missing));

    // both damaged: refused, naming both
    const fs::path both = two_checkpoints("both");
    flip_bit(both / "checkpoint.bin", "rho", 4);
    flip_bit(both / "checkpoint.prev.bin", "x", 0);
    const auto before = contents(both);
    r = restart(tmp.path, both);
    CHECK(r.code == 2);
    CHECK(r.err == "rsph: error: " + (both / "checkpoint.bin").string() +
                       ": particle array 'rho' does not match its checksum (the file is damaged); and " +
                       (both / "checkpoint.prev.bin").string() +
                       ": particle array 'x' does not match its checksum (the file is damaged)\n");
    CHECK(contents(both) == before);
}
