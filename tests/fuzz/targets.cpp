#include "targets.hpp"

#include <cxxabi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <typeinfo>

#include "cases/registry.hpp"
#include "cases/scheme_keys.hpp"
#include "core/particles.hpp"
#include "io/checkpoint.hpp"
#include "io/params.hpp"
#include "io/initial_conditions.hpp"
#include "io/snapshot.hpp"

namespace rsph::fuzz {
namespace {

std::filesystem::path& scratch() {
    static std::filesystem::path dir;
    return dir;
}

// The file a reading target is given; written anew for every input.
std::filesystem::path input_file(std::string_view extension) {
    const auto& dir = scratch_dir();
    std::filesystem::create_directories(dir);
    return dir / ("input" + std::string(extension));
}

void write_file(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!os.flush()) throw std::logic_error("fuzz: cannot write the input to " + file.string());
}

std::string demangled(const std::type_info& t) {
    int status = 0;
    std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
    return status == 0 && name ? name.get() : t.name();
}

// ---- yaml: the case parser, --set overrides, the schemas and the cases' semantic checks ----

constexpr std::string_view yaml_source = "fuzz_case.yaml";

void run_yaml(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::string text = input;
    std::vector<std::string> sets;
    std::size_t marker = input.rfind(set_marker, 0) == 0 ? 0 : input.find("\n" + std::string(set_marker));
    if (marker != std::string::npos) {
        if (marker != 0) ++marker;  // keep the newline that ends the YAML text
        text = input.substr(0, marker);
        std::size_t pos = marker + set_marker.size();
        while (pos < input.size()) {
            const std::size_t eol = std::min(input.find('\n', pos), input.size());
            sets.push_back(input.substr(pos, eol - pos));
            pos = eol + 1;
        }
    }
    const std::string source(yaml_source);
    // The same cases as the command line's (cases/registry.hpp).
    const io::Params p = io::params_from_text(text, source, sets, schema_of_case);
    const CaseEntry& entry = find_case(p.string("case"), source);
    (void)p.to_json(entry.schema());
    (void)scheme_from_params(p);
    (void)density_from_params(p);
    (void)entry.estimate(p);
}

std::vector<std::string> yaml_dictionary() {
    std::vector<std::string> d = {
        ":", ": ", "\n", "  ", "- ", "&a ", "*a", "<<: ", "<<: *a", "{", "}", "[", "]", ",", "? ", "|", ">",
        "'", "\"", "#", "---\n", "...\n", "%YAML 1.2\n", "!!str ", "!!int ", "!!binary ", "!tag ", "~", "null",
        "true", "no", "\t", "\\u0000", "\\x00", "1e308", "1e-310", "-0", "nan", ".nan", ".inf", "-.inf", "0x10",
        "0o17", "+1", "1_000", "4294967296", "9223372036854775807", "9223372036854775808", "-1",
        "18446744073709551616", "1e400", "0.", std::string(set_marker), "="};
    for (const auto& c : case_registry()) {
        d.push_back(c.name);
        for (const auto& k : c.schema().keys) {
            d.push_back(k.path);
            d.push_back(k.path + "=");
            for (const auto& choice : k.choices) d.push_back(choice);
        }
    }
    return d;
}

// ---- checkpoint: the reader of checkpoint.bin, into 1D and 3D particles ----

// A failure found inside a target that reads more than once (the verdict of the first read).
struct Failure : std::logic_error {
    using std::logic_error::logic_error;
};

std::string judge(const std::runtime_error& e, const std::string& source) {
    const std::string what = e.what();
    const std::string type = demangled(typeid(e));
    if (what.empty()) return type + " with an empty message";
    if (what.find('\n') != std::string::npos) return type + " with a message of several lines: " + what;
    if (what.find(source) == std::string::npos) return type + " without the file name: " + what;
    return {};
}

void run_checkpoint(const std::uint8_t* data, std::size_t size) {
    const auto file = input_file(".bin");
    write_file(file, data, size);
    // Both dimensions, each judged: a file of the other dimension is refused, and that refusal
    // must be as good as any other.
    try {
        Particles<1> p1;
        (void)io::read_checkpoint(file, p1);
    } catch (const std::runtime_error& e) {
        if (auto bad = judge(e, file.string()); !bad.empty()) throw Failure("1D read: " + bad);
    }
    Particles<3> p3;
    (void)io::read_checkpoint(file, p3);
}

// ---- checkpoint_sealed: checkpoints that the writer sealed, so the checks behind the checksums ----
// Input: one byte (bit 0: 1D or 3D), the header's JSON text, a NUL byte, then the particles' bytes,
// array after array in for_each_array's order (at most 64 particles, as many as the bytes fill).
// Random bytes in a file almost never get past its checksums; here the engine's own writer seals
// them, so the header's fields and the particles' values reach the reader's checks. A read that
// passes must give back what was written.

template <int D>
void sealed(const std::string& header, const std::uint8_t* data, std::size_t size) {
    Particles<D> in;
    std::size_t stride = 0;
    in.for_each_array([&](auto& arr) { stride += sizeof(typename std::remove_reference_t<decltype(arr)>::value_type); });
    in.resize(std::min<std::size_t>(64, size / stride));
    std::size_t at = 0;
    in.for_each_array([&](auto& arr) {
        const std::size_t bytes = arr.size() * sizeof(typename std::remove_reference_t<decltype(arr)>::value_type);
        if (bytes) std::memcpy(static_cast<void*>(arr.data()), data + at, bytes);
        at += bytes;
    });
    nlohmann::json meta = nlohmann::json::parse(header, nullptr, false);
    if (!meta.is_object()) meta = nlohmann::json::object();
    const auto file = input_file(".bin");
    io::write_checkpoint(file, in, meta);
    Particles<D> out;
    (void)io::read_checkpoint(file, out);
    bool same = out.size() == in.size();
    std::vector<std::pair<const void*, std::size_t>> a, b;
    in.for_each_array([&](auto& arr) { a.emplace_back(arr.data(), arr.size() * sizeof(arr[0])); });
    out.for_each_array([&](auto& arr) { b.emplace_back(arr.data(), arr.size() * sizeof(arr[0])); });
    for (std::size_t k = 0; same && k < a.size(); ++k)
        same = a[k].second == b[k].second && (a[k].second == 0 || std::memcmp(a[k].first, b[k].first, a[k].second) == 0);
    if (!same) throw Failure("the checkpoint read back differs from the one written");
}

void run_checkpoint_sealed(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return;
    const std::uint8_t* end = data + size;
    const std::uint8_t* nul = std::find(data + 1, end, std::uint8_t{0});
    const std::string header(reinterpret_cast<const char*>(data + 1), static_cast<std::size_t>(nul - data - 1));
    const std::uint8_t* particles = nul == end ? end : nul + 1;
    if (data[0] & 1)
        sealed<3>(header, particles, static_cast<std::size_t>(end - particles));
    else
        sealed<1>(header, particles, static_cast<std::size_t>(end - particles));
}

std::vector<std::string> json_dictionary() {
    return {"\"dimension\":", "\"particles\":", "\"time\":", "\"step\":", "\"dt\":", "\"parameters\":",
            "\"outputs\":", "\"timers\":", "\"build_id\":", "{", "}", "[", "]", ",", ":", "\"", "\\u0000",
            "\\ud800", "null", "true", "-1", "0", "1", "3", "1e308", "-0", "NaN", "1e999", "4294967296",
            "18446744073709551615", "18446744073709551616", "9223372036854775808", "-9223372036854775809"};
}

std::vector<std::string> checkpoint_dictionary() {
    auto d = json_dictionary();
    d.push_back(std::string(io::checkpoint_magic, sizeof io::checkpoint_magic));
    return d;
}

// ---- snapshot: the HDF5 snapshot reader and the initial-conditions reader ----

void run_snapshot(const std::uint8_t* data, std::size_t size) {
    const auto file = input_file(".h5");
    write_file(file, data, size);
    // The same file as initial conditions (an rsph snapshot is a valid IC file), each judged.
    try {
        (void)io::read_initial_conditions_header(file);
        (void)io::read_initial_conditions(file);
    } catch (const std::runtime_error& e) {
        if (auto bad = judge(e, file.string()); !bad.empty()) throw Failure("initial conditions: " + bad);
    }
    (void)io::read_snapshot(file);
}

std::vector<std::string> snapshot_dictionary() {
    return {"\x89HDF\r\n\x1a\n", "OHDR", "OCHK", "TREE", "HEAP", "GCOL", "FRHP", "FSHD", "BTHD", "BTIN", "BTLF",
            "SNOD", "Header", "Units", "PartType0", "ParticleIDs", "Coordinates", "Velocities", "Masses",
            "Densities", "Pressures", "InternalEnergies", "SmoothingLengths", "Origin", "Time", "Dimension",
            "BoxSize", "Scheme", "InternalEnergy", "SmoothingLength", "Density", "BoxLowerCorner", "Periodic",
            std::string("\xff\xff\xff\xff\xff\xff\xff\xff", 8)};
}

std::string scratch_source(std::string_view extension) { return input_file(extension).string(); }

}  // namespace

void set_scratch_dir(const std::filesystem::path& dir) { scratch() = dir; }

const std::filesystem::path& scratch_dir() {
    auto& dir = scratch();
    if (dir.empty()) dir = std::filesystem::temp_directory_path() / ("rsph_fuzz_" + std::to_string(getpid()));
    return dir;
}

const std::vector<Target>& targets() {
    static const std::vector<Target> all = {
        {"yaml", ".yaml", run_yaml, [] { return std::string(yaml_source); }, yaml_dictionary},
        {"checkpoint", ".bin", run_checkpoint, [] { return scratch_source(".bin"); }, checkpoint_dictionary},
        {"checkpoint_sealed", ".seed", run_checkpoint_sealed, [] { return scratch_source(".bin"); }, checkpoint_dictionary},
        {"snapshot", ".h5", run_snapshot, [] { return scratch_source(".h5"); }, snapshot_dictionary},
    };
    return all;
}

const Target* find_target(std::string_view name) {
    for (const auto& t : targets())
        if (t.name == name) return &t;
    return nullptr;
}

Verdict verdict(const Target& target, const std::uint8_t* data, std::size_t size) {
    try {
        target.run(data, size);
        return {};
    } catch (const Failure& e) {
        return {false, e.what()};
    } catch (const std::runtime_error& e) {  // rsph::io::ParamError included
        if (std::string bad = judge(e, target.source()); !bad.empty()) return {false, bad};
        return {true, e.what()};
    } catch (const std::exception& e) {
        return {false, demangled(typeid(e)) + ": " + e.what()};
    } catch (...) {
        return {false, "an exception of unknown type"};
    }
}

}  // namespace rsph::fuzz
