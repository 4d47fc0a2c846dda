#pragma once
// Checkpoints: the complete particle state (every SoA array, boundary and inlet particles
// included) and a JSON header (time, step, the case's own counters, the resolved parameters) in
// one binary file, written under a temporary name and renamed, so a killed run keeps its last
// complete checkpoint; the one before it is kept as checkpoint.prev.bin. Loading one and
// continuing gives bitwise the same run as never stopping.
//
// Layout (byte offsets; integers in the machine's own byte order, like the arrays: little-endian
// on x86-64):
//     0       8 bytes   magic "RSPHCKP3"
//     8       8 bytes   L, the header's length, at most checkpoint_header_limit
//     16      L bytes   the header, JSON: the case's fields, "dimension", "particles" (N) and
//                       "sections", one {"name", "xxh64"} per array of Particles::array_names
//     16+L    8 bytes   XXH64 of the header's L bytes (io/xxhash64.hpp)
//     24+L              the arrays in that order, N elements each, back to back; the file ends there
// Nothing is trusted before it is checked: the lengths against the file's size before anything is
// allocated, the header against its checksum before it is parsed, every array against its
// checksum, then the particles' values (read_checkpoint). Every failure is one CheckpointError,
// "FILE: what is wrong".
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/particles.hpp"
#include "io/atomic_file.hpp"
#include "io/params.hpp"
#include "io/xxhash64.hpp"

namespace rsph::io {

// 2: with dhdt; 3: checksummed header and arrays, the header's checksum after it
inline constexpr char checkpoint_magic[8] = {'R', 'S', 'P', 'H', 'C', 'K', 'P', '3'};
// The largest header read: the longest a run writes is the free jet's, which grows by a few
// hundred bytes per output time (its jet-front table and snapshot list), far below this.
inline constexpr std::uint64_t checkpoint_header_limit = 16u << 20;

// A checkpoint that cannot be used: what() is "FILE: REASON". A ParamError, so that the command
// line reports it in one line with exit code 2, like any other input that is refused.
class CheckpointError : public ParamError {
public:
    CheckpointError(const std::filesystem::path& file, std::string reason);
    const std::filesystem::path& file() const noexcept { return file_; }
    const std::string& reason() const noexcept { return reason_; }

private:
    std::filesystem::path file_;
    std::string reason_;
};

// DIR/checkpoint.prev.bin for DIR/checkpoint.bin: where write_checkpoint keeps the one before.
std::filesystem::path previous_checkpoint(const std::filesystem::path& file);

// The header's fields, each checked for presence and type as it is read; a missing or mistyped
// one is a CheckpointError naming the field (never the JSON library's own text).
class CheckpointHeader {
public:
    CheckpointHeader(std::filesystem::path file, nlohmann::json j) : file_(std::move(file)), j_(std::move(j)) {}
    nlohmann::json release() { return std::move(j_); }

    bool has(std::string_view key) const { return j_.is_object() && j_.contains(key); }
    double real(std::string_view key) const;          // any finite number
    std::uint64_t count(std::string_view key) const;  // a non-negative integer
    std::string string(std::string_view key) const;
    const nlohmann::json& object(std::string_view key) const;
    const nlohmann::json& array(std::string_view key) const;
    // f(the field's value); an error of the JSON library inside f (a nested value of the wrong
    // form) becomes a CheckpointError naming the field.
    template <class F>
    decltype(auto) read(std::string_view key, F&& f) const {
        const nlohmann::json& v = field(key);
        try {
            return f(v);
        } catch (const nlohmann::json::exception&) {
            fail("header field '" + std::string(key) + "' does not have the form this build writes");
        }
    }
    [[noreturn]] void fail(const std::string& reason) const { throw CheckpointError(file_, reason); }

private:
    const nlohmann::json& field(std::string_view key) const;
    [[noreturn]] void wrong_type(std::string_view key, const char* expected) const;

    std::filesystem::path file_;
    nlohmann::json j_;
};

namespace detail {

// What the arrays of Particles<D> look like in a file.
struct ParticleLayout {
    int dimension = 0;
    std::array<std::size_t, Particles<1>::array_names.size()> element_bytes{};
};

template <int D>
ParticleLayout particle_layout() {
    ParticleLayout l{D, {}};
    Particles<D> none;
    std::size_t k = 0;
    none.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        // plain values: numbers, enums and fixed-size Eigen matrices (contiguous doubles)
        static_assert(std::is_trivially_copyable_v<T> || sizeof(T) % sizeof(double) == 0);
        l.element_bytes[k++] = sizeof(T);
    });
    return l;
}

// A checkpoint opened and checked up to its arrays: the header verified and parsed, its particle
// count consistent with the file's size, `in` at the first array.
struct OpenedCheckpoint {
    std::ifstream in;
    CheckpointHeader header;
    std::uint64_t particles = 0;
    std::vector<std::uint64_t> checksums;  // one per array
};
OpenedCheckpoint open_checkpoint(const std::filesystem::path& file, const ParticleLayout& layout);

// The header as write_checkpoint writes it, with dimension, particle count and the sections'
// checksums added; and the bytes before and after the header text.
std::string seal_header(nlohmann::json& meta, int dimension, std::size_t particles,
                        const std::vector<std::uint64_t>& checksums);
std::string checkpoint_preamble(std::string_view header);
std::string header_checksum_bytes(std::string_view header);

// Moves FILE (if there is one) to previous_checkpoint(FILE).
void keep_previous_checkpoint(const std::filesystem::path& file);

std::string describe_particle(std::size_t index, std::uint64_t id);

}  // namespace detail

// Writes the checkpoint FILE: under FILE.tmp, then the checkpoint FILE held before is renamed to
// checkpoint.prev.bin and FILE.tmp onto FILE. A kill between the two renames leaves FILE.tmp and
// the previous checkpoint, which --restart falls back to (driver/restart.hpp).
template <int D>
void write_checkpoint(const std::filesystem::path& file, Particles<D>& p, nlohmann::json meta) {
    std::vector<std::uint64_t> checksums;
    p.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        checksums.push_back(xxh64(arr.data(), arr.size() * sizeof(T)));
    });
    const std::string header = detail::seal_header(meta, D, p.size(), checksums);
    AtomicFile os(file);  // FILE.tmp renamed onto FILE; a failure is a WriteError with the system's reason
    os.write(detail::checkpoint_preamble(header));
    os.write(header);
    os.write(detail::header_checksum_bytes(header));
    p.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        os.write(arr.data(), arr.size() * sizeof(T));
    });
    detail::keep_previous_checkpoint(file);
    os.commit();
}

// The first particle whose values no run writes (a kind outside ParticleKind, an origin other
// than 0 or 1, a non-finite number, a mass, density or smoothing length that is not positive, a
// fluid particle's internal energy that is not positive, an ID that another particle has too):
// throws a CheckpointError naming it.
template <int D>
void check_checkpoint_particles(const std::filesystem::path& file, const Particles<D>& p) {
    auto bad = [&](std::size_t i, const std::string& what) {
        throw CheckpointError(file, detail::describe_particle(i, p.id[i]) + ": " + what);
    };
    auto positive = [&](std::size_t i, const char* name, double v) {
        if (!std::isfinite(v) || !(v > 0.0))
            bad(i, std::string(name) + " = " + number_text(v) + ", not a finite positive number");
    };
    auto finite = [&](std::size_t i, const char* name, const auto& v) {
        if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(v)>>) {
            if (!std::isfinite(v)) bad(i, std::string(name) + " = " + number_text(v) + ", not finite");
        } else if (!v.allFinite()) {
            bad(i, std::string(name) + " has a component that is not finite");
        }
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto k = static_cast<unsigned>(p.kind[i]);
        if (k > static_cast<unsigned>(ParticleKind::outlet))
            bad(i, "kind " + std::to_string(k) + " is none of fluid, boundary, inlet, wall, outlet (0-4)");
        if (p.origin[i] != 0 && p.origin[i] != 1) bad(i, "origin " + std::to_string(p.origin[i]) + " is neither 0 nor 1");
        finite(i, "x", p.x[i]);
        finite(i, "v", p.v[i]);
        positive(i, "m", p.m[i]);
        positive(i, "rho", p.rho[i]);
        positive(i, "h", p.h[i]);
        if (p.kind[i] == ParticleKind::fluid) positive(i, "e", p.e[i]);
        finite(i, "e", p.e[i]);
        finite(i, "p", p.p[i]);
        finite(i, "c", p.c[i]);
        finite(i, "dhdt", p.dhdt[i]);
        finite(i, "a", p.a[i]);
        finite(i, "dedt", p.dedt[i]);
        finite(i, "vhalf", p.vhalf[i]);
    }
    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return p.id[a] != p.id[b] ? p.id[a] < p.id[b] : a < b;
    });
    for (std::size_t q = 1; q < order.size(); ++q)
        if (p.id[order[q]] == p.id[order[q - 1]])
            bad(order[q], "its id is also that of particle " + std::to_string(order[q - 1]) + " (IDs must be unique)");
}

// Fills `p` from the checkpoint FILE and returns its header, once every check above has passed;
// throws a CheckpointError otherwise (and then `p` may hold part of the file).
template <int D>
nlohmann::json read_checkpoint(const std::filesystem::path& file, Particles<D>& p) {
    detail::OpenedCheckpoint f = detail::open_checkpoint(file, detail::particle_layout<D>());
    p.resize(f.particles);
    std::size_t k = 0;
    p.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        const std::size_t bytes = arr.size() * sizeof(T);
        f.in.read(reinterpret_cast<char*>(arr.data()), static_cast<std::streamsize>(bytes));
        if (!f.in) throw CheckpointError(file, "could not read its particle arrays (it changed while being read?)");
        if (xxh64(arr.data(), bytes) != f.checksums[k])
            throw CheckpointError(file, std::string("particle array '") + Particles<D>::array_names[k] +
                                            "' does not match its checksum (the file is damaged)");
        ++k;
    });
    check_checkpoint_particles(file, p);
    return f.header.release();
}

// A run continued with --restart must have the keys of the run that wrote the checkpoint in
// `dir` (its meta["parameters"]); only t_end and the limits.* keys may differ.
void require_same_keys_but_t_end(const Params& params, const Schema& schema, const nlohmann::json& parameters,
                                 const std::filesystem::path& dir);

}  // namespace rsph::io
