#pragma once
// Shared by the checkpoint and restart tests: a scratch folder, a file's bytes, checkpoints forged
// from a good one with their checksums made right again (through the engine's own writer and
// sealing, so that each check behind the checksums is reached on its own), and the project's
// comparison of two run folders.
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/particles.hpp"
#include "io/checkpoint.hpp"

namespace rsph::test {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary folder, removed afterwards.
struct ScratchDir {
    fs::path path;
    explicit ScratchDir(const std::string& tag) {
        static std::atomic<int> counter{0};
        path = fs::temp_directory_path() / ("rsph_" + tag + "_" + std::to_string(::getpid()) + "_" +
                                            std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

inline std::string file_bytes(const fs::path& f) {
    std::ifstream is(f, std::ios::binary);
    std::ostringstream os;
    os << is.rdbuf();
    return os.str();
}

inline void put_bytes(const fs::path& f, const std::string& bytes) {
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
}

// bench/compare_snapshots.py: the two run folders hold bitwise the same snapshots, jet-front table
// and summary results.
inline bool same_run(const fs::path& a, const fs::path& b) {
    const std::string cmd = "/usr/bin/python3 '" RSPH_SOURCE_DIR "/bench/compare_snapshots.py' '" + a.string() + "' '" +
                            b.string() + "'";
    return std::system(cmd.c_str()) == 0;
}

// A checkpoint's bytes taken apart at its header (io/checkpoint.hpp's layout).
struct CheckpointParts {
    std::string header;  // the JSON text
    std::string arrays;  // everything after the header's checksum
};

inline CheckpointParts split_checkpoint(const std::string& bytes) {
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + 8, sizeof length);
    return {bytes.substr(16, length), bytes.substr(16 + length + 8)};
}

// The parts joined again, the header's length and checksum those of `header`.
inline std::string join_checkpoint(const std::string& header, const std::string& arrays) {
    return io::detail::checkpoint_preamble(header) + header + io::detail::header_checksum_bytes(header) + arrays;
}

// The checkpoint `file` with its header's JSON changed by edit(header) and sealed again.
template <class Edit>
void reseal_header(const fs::path& file, Edit&& edit) {
    CheckpointParts parts = split_checkpoint(file_bytes(file));
    nlohmann::json header = nlohmann::json::parse(parts.header);
    edit(header);
    put_bytes(file, join_checkpoint(header.dump(), parts.arrays));
}

// The good checkpoint `file` rewritten by the engine's writer after edit(particles, header), so
// that every checksum matches what was edited.
template <int D, class Edit>
void rewrite_checkpoint(const fs::path& file, Edit&& edit) {
    Particles<D> p;
    nlohmann::json header = io::read_checkpoint(file, p);
    edit(p, header);
    const fs::path forged = file.parent_path() / "forged.bin";
    io::write_checkpoint(forged, p, header);
    fs::rename(forged, file);
}

// Byte offset in a checkpoint of element i of the particle array `name`.
template <int D>
std::size_t array_offset(const std::string& bytes, const std::string& name, std::size_t i) {
    const CheckpointParts parts = split_checkpoint(bytes);
    const std::size_t n = nlohmann::json::parse(parts.header).at("particles").get<std::size_t>();
    const io::detail::ParticleLayout layout = io::detail::particle_layout<D>();
    std::size_t at = bytes.size() - parts.arrays.size(), k = 0;
    while (Particles<D>::array_names[k] != name) at += n * layout.element_bytes[k++];
    return at + i * layout.element_bytes[k];
}

}  // namespace rsph::test
