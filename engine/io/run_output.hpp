#pragma once
// A run's output folder: numbered snapshots, the XDMF index beside them, JSON/CSV files, each
// written atomically (temporary name, then rename; a failure is a WriteError, atomic_file.hpp),
// and locked for the run's life (folder_lock.hpp).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/folder_lock.hpp"
#include "io/xdmf.hpp"

namespace rsph::io {

void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j);

// Writes a run's summary.json, the last thing a run writes. A run stopped by a write failure
// (`stopped_by`) records it there (status "failed", the failure) while the disk still has room for
// that, and the failure is then thrown; where the summary cannot be written either, the thrown
// message says so and why, and likewise for a run that failed otherwise (summary["failure"]).
void write_summary(const std::filesystem::path& file, const nlohmann::json& summary,
                   const std::optional<WriteError>& stopped_by);

class RunOutput {
public:
    explicit RunOutput(std::filesystem::path dir, FolderLock lock = {});

    const std::filesystem::path& dir() const { return dir_; }
    // The next snapshot's file name (snapshot_NNNN.h5), and recording it once it is in place
    // (distributed/snapshot_share.hpp writes it), which rewrites snapshots.xmf.
    std::string next_snapshot_name() const;
    void add_snapshot(XdmfEntry e);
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
    FolderLock lock_;  // the folder's, for as long as the run writes into it
};

// The output folder of a run, created if need be and locked (FolderBusy when another run holds
// it, before anything in it is touched), holding only this run's files: a snapshot that
// is not in `restored_outputs` (the series a checkpoint recorded; empty for a fresh run) is
// removed, so the folder never mixes two runs' snapshots (the last snapshot is always the final
// state). A fresh run (continuing = false) also removes the previous run's snapshots.xmf,
// summary.json, checkpoint.bin, checkpoint.prev.bin, jet_front.csv and exact.csv; a continued one
// keeps them until it rewrites them. Files that rsph does not write are left alone.
RunOutput open_run_output(const std::filesystem::path& dir, const nlohmann::json& restored_outputs, bool continuing);

}  // namespace rsph::io
