#pragma once
// XDMF index over the HDF5 snapshots (see snapshot.hpp): one temporal collection of particle
// grids, so ParaView opens a whole run as a time series without a custom reader.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rsph::io {

struct XdmfEntry {
    std::string file_name;  // relative to the .xmf file, e.g. "snapshot_0003.h5"
    double time = 0;
    std::size_t n = 0;      // particle count
    int dimension = 1;
    bool has_origin = false;
};

// Rewrites the whole index (tmp + rename, like write_snapshot), in the order given.
// Throws WriteError (atomic_file.hpp) naming the file and the system's reason on failure.
void write_xdmf(const std::filesystem::path& xmf_file, const std::vector<XdmfEntry>& entries);

}  // namespace rsph::io
