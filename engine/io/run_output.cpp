#include "io/run_output.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace rsph::io {

void write_text_atomic(const std::filesystem::path& file, const std::string& text) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw std::runtime_error("cannot write " + tmp.string());
        os << text;
        os.flush();
        if (!os) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error("cannot write " + tmp.string());
        }
    }
    std::filesystem::rename(tmp, file);
}

void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j) {
    write_text_atomic(file, j.dump(2) + "\n");
}

RunOutput::RunOutput(std::filesystem::path dir) : dir_(std::move(dir)) {}

std::string RunOutput::write_snapshot(const SnapshotData& s) {
    char name[64];
    std::snprintf(name, sizeof name, "snapshot_%04zu.h5", entries_.size());
    io::write_snapshot(dir_ / name, s);
    entries_.push_back({name, s.time, s.size(), s.dimension, !s.origin.empty()});
    write_xdmf(dir_ / "snapshots.xmf", entries_);
    return name;
}

}  // namespace rsph::io
