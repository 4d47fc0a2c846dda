#pragma once
// A run's output folder: numbered snapshots, the XDMF index beside them, JSON/CSV files, each
// written atomically (temporary name, then rename).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/snapshot.hpp"
#include "io/xdmf.hpp"

namespace rsph::io {

void write_text_atomic(const std::filesystem::path& file, const std::string& text);
void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j);

class RunOutput {
public:
    explicit RunOutput(std::filesystem::path dir);

    const std::filesystem::path& dir() const { return dir_; }
    // Writes snapshot_NNNN.h5 and rewrites snapshots.xmf; returns the snapshot's file name.
    std::string write_snapshot(const SnapshotData& s);
    const std::vector<XdmfEntry>& entries() const { return entries_; }
    void restore(std::vector<XdmfEntry> e) { entries_ = std::move(e); }

private:
    std::filesystem::path dir_;
    std::vector<XdmfEntry> entries_;
};

}  // namespace rsph::io
