// The checkpoint format (io/checkpoint.hpp): XXH64 against the reference implementation, the
// layout and an exact round trip, the previous checkpoint kept, and every check of the reader,
// each reached on its own (the files forged with their checksums right) and each a
// CheckpointError of one line naming the file and what is wrong.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "cases/shock_tube_case.hpp"
#include "checkpoint_files.hpp"
#include "io/checkpoint.hpp"
#include "io/params.hpp"
#include "io/xxhash64.hpp"

namespace fs = std::filesystem;
using rsph::ParticleKind;
using rsph::Particles;
using rsph::io::CheckpointError;
using rsph::test::file_bytes;
using rsph::test::put_bytes;

namespace {

// Three particles of different kinds, every value distinct.
Particles<1> three_particles() {
    Particles<1> p;
    p.append(rsph::Vec<1>(-0.1), rsph::Vec<1>(0.5), 0.02, 1.0, 1.0, 2.5, 0.018, 7, ParticleKind::fluid);
    p.append(rsph::Vec<1>(0.2), rsph::Vec<1>(0.0), 0.02, 0.25, 0.1795, 1.795, 0.07, 3, ParticleKind::fluid);
    p.append(rsph::Vec<1>(0.5), rsph::Vec<1>(0.0), 0.02, 0.25, 0.1795, 1.795, 0.07, 11, ParticleKind::boundary);
    p.dhdt[0] = -0.25;
    p.c[1] = 1.0;
    p.a[0] = rsph::Vec<1>(3.0);
    p.dedt[1] = -1.5;
    p.vhalf[2] = rsph::Vec<1>(0.125);
    return p;
}

// The CheckpointError that reading `file` gives (empty if it reads).
std::string refusal(const fs::path& file) {
    Particles<1> p;
    try {
        rsph::io::read_checkpoint(file, p);
    } catch (const CheckpointError& e) {
        CHECK(std::string(e.what()) == file.string() + ": " + e.reason());
        CHECK(e.reason().find('\n') == std::string::npos);
        return e.reason();
    }
    return {};
}

}  // namespace

TEST_CASE("checkpoint: xxh64 gives the reference implementation's values") {
    // XXH64 with seed 0 as xxHash 0.8.1's libxxhash computes it (the first three are also the
    // specification's examples): empty, under 4 bytes, under 32 (tails of 8, 4 and 1 bytes), and
    // 768 bytes (24 stripes of 32).
    using rsph::io::xxh64;
    CHECK(xxh64("") == 0xef46db3751d8e999ULL);
    CHECK(xxh64(nullptr, 0) == 0xef46db3751d8e999ULL);  // an empty vector's data() may be null
    CHECK(xxh64("a") == 0xd24ec4f1a98c6e5bULL);
    CHECK(xxh64("abc") == 0x44bc2cf5ad770999ULL);
    CHECK(xxh64("Nobody inspects the spammish repetition") == 0xfbcea83c8a378bf1ULL);
    std::string bytes;
    for (int k = 0; k < 768; ++k) bytes.push_back(static_cast<char>(k % 256));
    CHECK(xxh64(bytes) == 0x8e03c838c596036fULL);
}

TEST_CASE("checkpoint: the layout, an exact round trip and the previous checkpoint kept") {
    rsph::test::ScratchDir dir("checkpoint");
    const fs::path file = dir.path / "checkpoint.bin";
    Particles<1> p = three_particles();
    rsph::io::write_checkpoint(file, p, {{"time", 0.01}, {"note", "first"}});
    const std::string bytes = file_bytes(file);
    CHECK(bytes.substr(0, 8) == "RSPHCKP3");
    const auto parts = rsph::test::split_checkpoint(bytes);
    const auto header = nlohmann::json::parse(parts.header);
    CHECK(header.at("dimension") == 1);
    CHECK(header.at("particles") == 3);
    REQUIRE(header.at("sections").size() == Particles<1>::array_names.size());
    CHECK(header.at("sections")[3].at("name") == "rho");
    std::uint64_t sum = 0;
    std::memcpy(&sum, bytes.data() + 16 + parts.header.size(), sizeof sum);
    CHECK(sum == rsph::io::xxh64(parts.header));
    // 1D: x, v, m, rho, p, e, h, dhdt, c, id, a, dedt, vhalf of 8 bytes, kind 1, origin 4
    CHECK(parts.arrays.size() == 3 * (13 * 8 + 1 + 4));

    Particles<1> q;
    const auto back = rsph::io::read_checkpoint(file, q);
    CHECK(back.at("note") == "first");
    CHECK(q.x == p.x);
    CHECK(q.v == p.v);
    CHECK(q.rho == p.rho);
    CHECK(q.dhdt == p.dhdt);
    CHECK(q.id == p.id);
    CHECK(q.kind == p.kind);
    CHECK(q.a == p.a);
    CHECK(q.vhalf == p.vhalf);

    // the next one moves this one to checkpoint.prev.bin
    rsph::io::write_checkpoint(file, p, {{"time", 0.02}, {"note", "second"}});
    CHECK(rsph::io::previous_checkpoint(file) == dir.path / "checkpoint.prev.bin");
    CHECK(file_bytes(dir.path / "checkpoint.prev.bin") == bytes);
    CHECK(rsph::io::read_checkpoint(file, q).at("note") == "second");
    CHECK(!fs::exists(dir.path / "checkpoint.bin.tmp"));
}

TEST_CASE("checkpoint: the reader refuses every kind of damage, naming it") {
    rsph::test::ScratchDir dir("checkpoint");
    const fs::path file = dir.path / "checkpoint.bin";
    Particles<1> good = three_particles();
    rsph::io::write_checkpoint(file, good, {{"time", 0.01}});
    const std::string bytes = file_bytes(file);
    auto damaged = [&](std::string b) {
        put_bytes(file, b);
        return refusal(file);
    };
    auto flipped = [&](const char* array, std::size_t i) {
        std::string b = bytes;
        b[rsph::test::array_offset<1>(b, array, i) + 2] ^= 0x10;
        return damaged(b);
    };
    CHECK(flipped("rho", 1) == "particle array 'rho' does not match its checksum (the file is damaged)");
    CHECK(flipped("x", 0) == "particle array 'x' does not match its checksum (the file is damaged)");
    std::string b = bytes;
    b[20] ^= 0x01;  // in the header
    CHECK(damaged(b) == "its header does not match its checksum (the file is damaged)");
    CHECK(damaged(bytes + "12345678") == "8 bytes after its last particle array (the 3 particles of its header take 327)");
    CHECK(damaged(bytes.substr(0, bytes.size() - 5)).starts_with(
        "its header's 3 particles need 109 bytes each, more than the 322 bytes of particle arrays in the file"));
    CHECK(damaged(bytes.substr(0, 30)).starts_with("truncated: its header of "));
    CHECK(damaged(bytes.substr(0, 5)) == "not an rsph checkpoint (it does not begin with RSPHCKP3)");
    CHECK(damaged("").starts_with("not an rsph checkpoint"));
    b = bytes;
    b[7] = '2';
    CHECK(damaged(b) == "a checkpoint of format 2; this build reads format 3 (continue it with the build that wrote it)");
    b = bytes;
    const std::uint64_t huge = std::uint64_t{1} << 62;
    std::memcpy(b.data() + 8, &huge, sizeof huge);
    CHECK(damaged(b) == "its header length 4611686018427387904 bytes is over the limit of 16 MiB");
    fs::remove(file);
    CHECK(refusal(file) == "missing");

    // sealed again: the checks behind the header's checksum
    auto resealed = [&](auto edit) {
        put_bytes(file, bytes);
        rsph::test::reseal_header(file, edit);
        return refusal(file);
    };
    using nlohmann::json;
    CHECK(resealed([](json& h) { h["particles"] = 4; }).starts_with("its header's 4 particles need 109 bytes each"));
    CHECK(resealed([](json& h) { h["particles"] = std::uint64_t{1} << 62; })
              .starts_with("its header's 4611686018427387904 particles need 109 bytes each"));
    CHECK(resealed([](json& h) { h["particles"] = 2; }) == "109 bytes after its last particle array (the 2 particles of "
                                                            "its header take 218)");
    CHECK(resealed([](json& h) { h["particles"] = "3"; }) == "header field 'particles' is a string, not a non-negative integer");
    CHECK(resealed([](json& h) { h["particles"] = -3; }) == "header field 'particles' is a number, not a non-negative integer");
    CHECK(resealed([](json& h) { h.erase("dimension"); }) == "header field 'dimension' is missing");
    CHECK(resealed([](json& h) { h["dimension"] = 3; }) == "written by a run in 3D; this case is 1D");
    CHECK(resealed([](json& h) { h["sections"][3]["xxh64"] = "abc"; }) ==
          "entry 3 of its header's sections is not {\"name\": \"rho\", \"xxh64\": 16 hex digits}");
    CHECK(resealed([](json& h) { h["sections"].erase(14); }) == "its header lists 14 particle arrays; this build writes 15");
    // not JSON, and JSON that is no object, nests absurdly deep or overflows a double
    auto text = [&](const std::string& header) {
        put_bytes(file, rsph::test::join_checkpoint(header, rsph::test::split_checkpoint(bytes).arrays));
        return refusal(file);
    };
    const std::string header = rsph::test::split_checkpoint(bytes).header;
    CHECK(text(header.substr(0, header.size() - 1)) ==
          "header is not valid JSON (at byte " + std::to_string(header.size()) + " of " + std::to_string(header.size() - 1) + ")");
    CHECK(text("[1, 2]") == "its header is not a JSON object");
    CHECK(text("{\"a\": " + std::string(100, '[') + std::string(100, ']') + "}") == "header nests deeper than 32 levels");
    CHECK(text("{\"a\": 1e999}") == "header is not valid JSON (a number out of range)");

    // rewritten whole: the particles' own checks
    auto forged = [&](auto edit) {
        put_bytes(file, bytes);
        rsph::test::rewrite_checkpoint<1>(file, [&](Particles<1>& p, json&) { edit(p); });
        return refusal(file);
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(forged([](Particles<1>& p) { p.kind.assign(3, static_cast<ParticleKind>(0xff)); }) ==
          "particle 0 (id 7): kind 255 is none of fluid, boundary, inlet, wall, outlet (0-4)");
    CHECK(forged([](Particles<1>& p) { p.id[2] = 7; }) == "particle 2 (id 7): its id is also that of particle 0 (IDs must be unique)");
    CHECK(forged([](Particles<1>& p) { p.origin[1] = 2; }) == "particle 1 (id 3): origin 2 is neither 0 nor 1");
    CHECK(forged([&](Particles<1>& p) { p.x[1][0] = nan; }) == "particle 1 (id 3): x has a component that is not finite");
    CHECK(forged([](Particles<1>& p) { p.m[2] = 0.0; }) == "particle 2 (id 11): m = 0, not a finite positive number");
    CHECK(forged([](Particles<1>& p) { p.rho[0] = -1.0; }) == "particle 0 (id 7): rho = -1, not a finite positive number");
    CHECK(forged([](Particles<1>& p) { p.h[1] = HUGE_VAL; }) == "particle 1 (id 3): h = inf, not a finite positive number");
    CHECK(forged([](Particles<1>& p) { p.e[0] = 0.0; }) == "particle 0 (id 7): e = 0, not a finite positive number");
    CHECK(forged([](Particles<1>& p) { p.e[2] = 0.0; }).empty());  // a boundary particle's e may be 0
    CHECK(forged([&](Particles<1>& p) { p.dedt[2] = nan; }) == "particle 2 (id 11): dedt = nan, not finite");
}

TEST_CASE("checkpoint: header fields are read with their type checked") {
    const rsph::io::CheckpointHeader h("dir/checkpoint.bin", {{"t", 0.5},
                                                              {"n", 3},
                                                              {"s", "x"},
                                                              {"neg", -1},
                                                              {"big", 1e300},
                                                              {"list", {1, 2}},
                                                              {"null", nullptr}});
    auto reason = [&](auto read) {
        try {
            read();
        } catch (const CheckpointError& e) {
            CHECK(std::string(e.what()) == "dir/checkpoint.bin: " + e.reason());
            return e.reason();
        }
        return std::string();
    };
    CHECK(h.real("t") == 0.5);
    CHECK(h.real("n") == 3.0);
    CHECK(h.count("n") == 3);
    CHECK(h.string("s") == "x");
    CHECK(reason([&] { h.real("s"); }) == "header field 's' is a string, not a number");
    CHECK(reason([&] { h.count("neg"); }) == "header field 'neg' is a number, not a non-negative integer");
    CHECK(reason([&] { h.count("big"); }) == "header field 'big' is a number, not a non-negative integer");
    CHECK(reason([&] { h.object("list"); }) == "header field 'list' is an array, not an object");
    CHECK(reason([&] { h.array("null"); }) == "header field 'null' is null, not an array");
    CHECK(reason([&] { h.string("nowhere"); }) == "header field 'nowhere' is missing");
    CHECK(reason([&] { h.read("list", [](const nlohmann::json& a) { return a.at(5).get<int>(); }); }) ==
          "header field 'list' does not have the form this build writes");
}

TEST_CASE("checkpoint: a continued run may change t_end and the limits.* keys, nothing else") {
    const auto schema_for = [](const std::string&, const std::string&) -> const rsph::io::Schema& {
        return rsph::shock_tube_schema();
    };
    const std::string tube = "case: shock_tube\nleft: {rho: 1, p: 1}\nright: {rho: 0.25, p: 0.1795}\n"
                             "x_min: -0.4\nx_max: 0.4\nmass: 0.02\nt_end: 0.02\n";
    const auto then = rsph::io::params_from_text(tube, "a.yaml", {}, schema_for);
    const auto stored = then.to_json(rsph::shock_tube_schema());
    const auto with = [&](std::vector<std::string> sets) {
        return rsph::io::params_from_text(tube, "a.yaml", sets, schema_for);
    };
    CHECK_NOTHROW(rsph::io::require_same_keys_but_t_end(with({"t_end=0.05", "limits.max_particles=1e8"}),
                                                         rsph::shock_tube_schema(), stored, "DIR"));
    CHECK_THROWS_WITH_AS(rsph::io::require_same_keys_but_t_end(with({"cfl=0.2"}), rsph::shock_tube_schema(), stored, "DIR"),
                         doctest::Contains("'cfl' is 0.2 here, 0.25 there"), rsph::io::ParamError);
}
