#include "io/run_output.hpp"

#include <array>
#include <cstdio>
#include <string_view>
#include <utility>

namespace rsph::io {

void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j) {
    write_text_atomic(file, j.dump(2) + "\n");
}

void write_summary(const std::filesystem::path& file, const nlohmann::json& summary,
                   const std::optional<WriteError>& stopped_by) {
    try {
        write_json_atomic(file, summary);
    } catch (const WriteError& e) {
        if (stopped_by)
            throw WriteError(stopped_by->file(), stopped_by->reason() + "; " + file.filename().string() +
                                                     " could not be written either: " + e.reason());
        if (summary.contains("failure"))
            throw WriteError(file, e.reason() + " (it would have recorded that the run failed: " +
                                       summary.at("failure").get<std::string>() + ")");
        throw;
    }
    if (stopped_by) throw *stopped_by;
}

RunOutput::RunOutput(std::filesystem::path dir, FolderLock lock) : dir_(std::move(dir)), lock_(std::move(lock)) {}

std::string RunOutput::next_snapshot_name() const {
    char name[64];
    std::snprintf(name, sizeof name, "snapshot_%04zu.h5", entries_.size());
    return name;
}

void RunOutput::add_snapshot(XdmfEntry e) {
    entries_.push_back(std::move(e));
    write_xdmf(dir_ / "snapshots.xmf", entries_);
}

namespace {

// snapshot_NNNN.h5 (or its temporary snapshot_NNNN.h5.tmp): NNNN, else -1.
long snapshot_index(const std::string& name) {
    std::string_view n = name;
    if (n.ends_with(".tmp")) n.remove_suffix(4);
    if (!n.starts_with("snapshot_") || !n.ends_with(".h5")) return -1;
    n = n.substr(9, n.size() - 12);
    if (n.empty()) return -1;
    long index = 0;
    for (const char ch : n) {
        if (ch < '0' || ch > '9') return -1;
        index = 10 * index + (ch - '0');
    }
    return index;
}

}  // namespace

RunOutput open_run_output(const std::filesystem::path& dir, const nlohmann::json& restored_outputs, bool continuing) {
    namespace fs = std::filesystem;
    static constexpr std::array<std::string_view, 6> run_files{"snapshots.xmf", "summary.json", "checkpoint.bin",
                                                               "checkpoint.prev.bin", "jet_front.csv", "exact.csv"};
    FolderLock lock;
    try {
        fs::create_directories(dir);
        lock = FolderLock(dir);
        const long kept = static_cast<long>(restored_outputs.size());
        std::vector<fs::path> stale;
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (!entry.is_regular_file()) continue;
            const std::string name = entry.path().filename().string();
            const long index = snapshot_index(name);
            bool remove = index >= kept;
            if (!continuing)
                for (const auto f : run_files) remove = remove || name == f || name == std::string(f) + ".tmp";
            if (remove) stale.push_back(entry.path());
        }
        for (const auto& f : stale) fs::remove(f);
    } catch (const fs::filesystem_error& e) {
        throw WriteError(e.path1().empty() ? dir : e.path1(), e.code().message());
    }
    RunOutput out(dir, std::move(lock));
    out.restore(restored_outputs);
    return out;
}

}  // namespace rsph::io
