#pragma once
// Initial conditions from an HDF5 file in the SWIFT/GADGET IC layout, as SWIFT's and PySPH-style
// makeIC.py scripts write them: /Header with BoxSize (one number or three) and Dimension (3 if
// absent, as in GADGET), /PartType0 with Coordinates and Velocities (N x 3, or N x Dimension),
// Masses and InternalEnergy (N), and optionally SmoothingLength and ParticleIDs (N). Datasets of
// any numeric type are converted to double (IDs to unsigned 64-bit). An rsph snapshot is such a
// file too (it carries the singular names as links); its BoxLowerCorner and Periodic are read.
//
// Every problem (unreadable file, missing group, attribute or dataset, wrong shape, non-finite or
// non-positive mass, energy or smoothing length, duplicate IDs) is one ParamError naming the file
// and the dataset, raised before anything else is done.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace rsph::io {

struct InitialConditions {
    int dimension = 3;
    std::array<double, 3> box_size{};          // BoxSize (a scalar one applies to every axis)
    std::array<double, 3> box_lower_corner{};  // 0 unless the file is an rsph snapshot
    std::optional<std::array<int, 3>> periodic;  // what an rsph snapshot records
    std::vector<double> coordinates;  // N*3, components beyond `dimension` as in the file
    std::vector<double> velocities;   // N*3
    std::vector<double> masses, internal_energies;
    std::vector<double> smoothing_lengths;  // empty if the file has none
    std::vector<std::uint64_t> ids;         // empty if the file has none

    std::size_t size() const { return masses.size(); }
};

// The particle count and dimension only (for the run's estimate, before the whole file is read).
struct InitialConditionsHeader {
    int dimension = 3;
    std::size_t particles = 0;
};
InitialConditionsHeader read_initial_conditions_header(const std::filesystem::path& file);

InitialConditions read_initial_conditions(const std::filesystem::path& file);

}  // namespace rsph::io
