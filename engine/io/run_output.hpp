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
    // The snapshot series as a checkpoint keeps it, and back (a continued run appends to it).
    nlohmann::json entries_json() const {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& e : entries_) a.push_back({e.file_name, e.time, e.n, e.dimension, e.has_origin});
        return a;
    }
    void restore(const nlohmann::json& a) {
        entries_.clear();
        for (const auto& e : a)
            entries_.push_back({e.at(0).get<std::string>(), e.at(1).get<double>(), e.at(2).get<std::size_t>(),
                                e.at(3).get<int>(), e.at(4).get<bool>()});
    }

private:
    std::filesystem::path dir_;
    std::vector<XdmfEntry> entries_;
};

}  // namespace rsph::io
