#pragma once
// Checkpoints: the complete particle state (every SoA array, boundary and inlet particles
// included) and a JSON header (time, step, the case's own counters, the resolved parameters),
// in one binary file written under a temporary name and renamed, so a killed run keeps its last
// complete checkpoint. Loading one and continuing gives bitwise the same run as never stopping.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "core/particles.hpp"
#include "io/params.hpp"

namespace rsph::io {

inline constexpr char checkpoint_magic[8] = {'R', 'S', 'P', 'H', 'C', 'K', 'P', '2'};  // 2: with dhdt

template <int D>
void write_checkpoint(const std::filesystem::path& file, Particles<D>& p, nlohmann::json meta) {
    meta["dimension"] = D;
    meta["particles"] = p.size();
    const std::string header = meta.dump();
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw std::runtime_error("cannot write checkpoint " + tmp.string());
        os.write(checkpoint_magic, sizeof checkpoint_magic);
        const std::uint64_t len = header.size();
        os.write(reinterpret_cast<const char*>(&len), sizeof len);
        os.write(header.data(), static_cast<std::streamsize>(len));
        p.for_each_array([&](auto& arr) {
            using T = typename std::remove_reference_t<decltype(arr)>::value_type;
            // plain values: numbers, enums and fixed-size Eigen matrices (contiguous doubles)
            static_assert(std::is_trivially_copyable_v<T> || sizeof(T) % sizeof(double) == 0);
            os.write(reinterpret_cast<const char*>(arr.data()), static_cast<std::streamsize>(arr.size() * sizeof(T)));
        });
        os.flush();
        if (!os) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write checkpoint " + tmp.string());
        }
    }
    std::filesystem::rename(tmp, file);
}

// Fills `p` and returns the header; throws with the file name on any mismatch.
template <int D>
nlohmann::json read_checkpoint(const std::filesystem::path& file, Particles<D>& p) {
    std::ifstream is(file, std::ios::binary);
    if (!is) throw std::runtime_error("no checkpoint " + file.string());
    char magic[8];
    is.read(magic, sizeof magic);
    if (!is || std::memcmp(magic, checkpoint_magic, sizeof magic) != 0)
        throw std::runtime_error(file.string() + ": not an rsph checkpoint");
    std::uint64_t len = 0;
    is.read(reinterpret_cast<char*>(&len), sizeof len);
    std::string header(len, '\0');
    is.read(header.data(), static_cast<std::streamsize>(len));
    nlohmann::json meta = nlohmann::json::parse(header);
    if (meta.at("dimension").get<int>() != D) throw std::runtime_error(file.string() + ": checkpoint of another dimension");
    p.resize(meta.at("particles").get<std::size_t>());
    p.for_each_array([&](auto& arr) {
        using T = typename std::remove_reference_t<decltype(arr)>::value_type;
        is.read(reinterpret_cast<char*>(arr.data()), static_cast<std::streamsize>(arr.size() * sizeof(T)));
    });
    if (!is) throw std::runtime_error(file.string() + ": truncated checkpoint");
    return meta;
}

// A run continued with --restart must have the keys of the run that wrote the checkpoint in
// `dir` (its meta["parameters"]); only t_end may differ.
inline void require_same_keys_but_t_end(const Params& params, const Schema& schema, const nlohmann::json& meta,
                                        const std::filesystem::path& dir) {
    auto now = params.to_json(schema), then = meta.at("parameters");
    now.erase("t_end");
    then.erase("t_end");
    if (now != then)
        throw ParamError(params.source + ": the case's keys differ from those of the run in " + dir.string() +
                         " (only t_end may change on --restart)");
}

}  // namespace rsph::io
