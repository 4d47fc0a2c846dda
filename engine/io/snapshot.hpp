#pragma once
// HDF5 snapshots in the SWIFT/GADGET-2 layout (/Header, /Units, /PartType0), so that yt's
// gadget_hdf5 frontend and ParaView (through the XDMF index, see xdmf.hpp) read our runs.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rsph::io {

// Size of one internal unit in cgs, written to /Units under SWIFT's attribute names.
struct UnitSystem {
    double mass_cgs = 1.0;
    double length_cgs = 1.0;
    double time_cgs = 1.0;
    double current_cgs = 1.0;
    double temperature_cgs = 1.0;

    // kg, m, s (the 3D jet case); current and temperature stay 1.
    static constexpr UnitSystem si() { return {1000.0, 100.0, 1.0, 1.0, 1.0}; }

    friend bool operator==(const UnitSystem&, const UnitSystem&) = default;
};

struct SnapshotData {
    double time = 0;
    int dimension = 1;
    std::array<double, 3> box_size{};
    std::array<double, 3> box_lower_corner{};  // BoxSize cannot say that a tube spans [-0.4, 0.4]
    std::array<int, 3> periodic{};             // 1 on periodic axes
    std::string scheme;
    UnitSystem units{};

    std::vector<double> coordinates;  // N*3, row-major, unused components 0
    std::vector<double> velocities;   // N*3
    // N each
    std::vector<double> masses, densities, pressures, internal_energies, smoothing_lengths;
    std::vector<std::uint64_t> ids;     // N
    std::vector<std::int32_t> origin;   // empty, or N (written as /PartType0/Origin when non-empty)

    std::size_t size() const { return ids.size(); }
};

// Writes "<file>.tmp" in the same directory and renames it onto `file`, so the final name only
// ever holds a complete snapshot. Throws WriteError (atomic_file.hpp) naming the file on
// inconsistent array sizes or any HDF5/filesystem failure, with the system's reason where a
// system call failed ("No space left on device"); the .tmp is removed on failure.
void write_snapshot(const std::filesystem::path& file, const SnapshotData& data);

// How the ranks of a distributed run write one snapshot together: each holds rows
// [offset, offset + its size) of `total` in the global order and makes every call of the
// write below; the file is the one a single process writes of all the rows.
struct SnapshotShare {
    std::uint64_t offset = 0;
    std::uint64_t total = 0;
    bool root = true;     // the rank that renames the finished file into place
    bool origin = false;  // whether the file has /PartType0/Origin (the same on every rank)
    // Puts a file-access and a transfer property list on MPI-IO, collective (distributed/).
    std::function<void(std::int64_t fapl, std::int64_t dxpl)> use_mpi_io;
    // Each phase of the write ends with it: given this rank's failure (or none), returns the
    // lowest failing rank's on every rank, so that all of them stop at the same point and none
    // is left waiting in a call the others never make.
    std::function<std::optional<std::string>(const std::optional<std::string>&)> agree;

    // One process writing all of `d`'s rows.
    static SnapshotShare whole(const SnapshotData& d) { return {0, d.size(), true, !d.origin.empty(), {}, {}}; }
};

// write_snapshot of this rank's rows; every rank throws the same WriteError when any fails.
void write_snapshot(const std::filesystem::path& file, const SnapshotData& mine, const SnapshotShare& share);

// Reads a file written by write_snapshot (for tests and restarts). Throws std::runtime_error
// naming the file if it cannot be opened or lacks a required group, attribute or dataset.
SnapshotData read_snapshot(const std::filesystem::path& file);

}  // namespace rsph::io
