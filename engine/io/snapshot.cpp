#include "io/snapshot.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/hdf5_util.hpp"

namespace rsph::io {
namespace {

using namespace h5;

Handle make_space(std::initializer_list<hsize_t> dims) {
    if (dims.size() == 0) return {H5Screate(H5S_SCALAR), H5Sclose, "cannot create dataspace"};
    return {H5Screate_simple(static_cast<int>(dims.size()), dims.begin(), nullptr), H5Sclose,
            "cannot create dataspace"};
}

Handle make_group(hid_t parent, const char* name) {
    return {H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "cannot create group", name};
}

// n == 0 writes a scalar attribute, otherwise a 1-D array of n elements.
void write_attr(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, const void* data,
                hsize_t n = 0) {
    Handle space = n == 0 ? make_space({}) : make_space({n});
    Handle attr(H5Acreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "cannot create attribute", name);
    check(H5Awrite(attr.get(), mem_type, data), "cannot write attribute", name);
}

void write_attr(hid_t loc, const char* name, double value) {
    write_attr(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_attr(hid_t loc, const char* name, int value) {
    write_attr(loc, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value);
}

// Fixed-length, NUL-terminated: what SWIFT writes and what h5py/yt decode as bytes.
void write_attr(hid_t loc, const char* name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create string type", name);
    check(H5Tset_size(type.get(), value.size() + 1), "cannot size string type", name);
    check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "cannot pad string type", name);
    write_attr(loc, name, type.get(), type.get(), value.c_str());
}

// The rows this process writes (all of them on one process) and how it writes them.
struct Rows {
    hsize_t offset = 0, count = 0, total = 0;
    hid_t transfer = H5P_DEFAULT;  // collective MPI-IO in a distributed run
};

// One phase of a write that every rank of a distributed run makes: a failure on any rank is
// thrown on all of them, as the lowest failing rank states it (its system reason where a system
// call failed, "No space left on device"), so that none goes on into a call the others never make.
template <class F>
void phase(const SnapshotShare& share, F&& f) {
    std::optional<std::string> failure;
    try {
        f();
    } catch (const H5Failure& e) {
        failure = e.err != 0 ? system_reason(e.err) : e.what();
    } catch (const std::exception& e) {
        if (!share.agree) throw;
        failure = e.what();
    }
    if (share.agree) failure = share.agree(failure);
    if (failure) throw H5Failure(*failure);
}

// cols == 1 writes a 1-D dataset of `rows.total` elements, otherwise rows.total x cols; this
// process writes rows [offset, offset + count) from `data`.
void write_dataset(const SnapshotShare& share, hid_t group, const char* name, hid_t file_type, hid_t mem_type,
                   const void* data, const Rows& rows, hsize_t cols = 1) {
    std::optional<Handle> set, file_space;
    phase(share, [&] {
        file_space.emplace(cols == 1 ? make_space({rows.total}) : make_space({rows.total, cols}));
        set.emplace(H5Dcreate2(group, name, file_type, file_space->get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose, "cannot create dataset", name);
    });
    phase(share, [&] {
        // Zero-size datasets need no write (and HDF5 rejects a null buffer).
        if (rows.total * cols == 0) return;
        const hsize_t start[2] = {rows.offset, 0}, count[2] = {rows.count, cols};
        const hsize_t mem_rows = std::max<hsize_t>(rows.count, 1);
        Handle mem_space = cols == 1 ? make_space({mem_rows}) : make_space({mem_rows, cols});
        if (rows.count > 0) {
            check(H5Sselect_hyperslab(file_space->get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
                  "cannot select rows of dataset", name);
        } else {
            // A rank with no rows still takes part in the collective write.
            check(H5Sselect_none(file_space->get()), "cannot select rows of dataset", name);
            check(H5Sselect_none(mem_space.get()), "cannot select rows of dataset", name);
        }
        static const std::uint64_t no_rows = 0;
        check(H5Dwrite(set->get(), mem_type, mem_space.get(), file_space->get(), rows.transfer,
                       rows.count > 0 ? data : &no_rows),
              "cannot write dataset", name);
    });
    // Closing writes the data HDF5 still buffers: a failure here loses it.
    phase(share, [&] { set->close("cannot write dataset", name); });
}

void check_sizes(const SnapshotData& d, bool origin) {
    const std::size_t n = d.size();
    auto require = [](std::size_t got, std::size_t want, const char* field) {
        if (got != want)
            fail("array size mismatch (got " + std::to_string(got) + ", want " +
                     std::to_string(want) + ")",
                 field);
    };
    require(d.coordinates.size(), 3 * n, "coordinates");
    require(d.velocities.size(), 3 * n, "velocities");
    require(d.masses.size(), n, "masses");
    require(d.densities.size(), n, "densities");
    require(d.pressures.size(), n, "pressures");
    require(d.internal_energies.size(), n, "internal_energies");
    require(d.smoothing_lengths.size(), n, "smoothing_lengths");
    if (origin) require(d.origin.size(), n, "origin");
    if (d.dimension < 1 || d.dimension > 3) fail("dimension must be 1, 2 or 3");
}

void write_header(hid_t file, const SnapshotData& d, std::uint64_t n) {
    Handle header = make_group(file, "Header");
    const hid_t h = header.get();
    // GADGET-2 counts are 32-bit with the excess in a separate high word.
    const unsigned low = static_cast<unsigned>(n & 0xffffffffu);
    const unsigned high = static_cast<unsigned>(n >> 32);
    const unsigned this_file[6] = {low, 0, 0, 0, 0, 0};
    const unsigned high_word[6] = {high, 0, 0, 0, 0, 0};
    const double mass_table[6] = {0, 0, 0, 0, 0, 0};  // zero: masses are per particle
    write_attr(h, "Time", d.time);
    write_attr(h, "Dimension", d.dimension);
    write_attr(h, "NumPart_ThisFile", H5T_STD_U32LE, H5T_NATIVE_UINT, this_file, 6);
    write_attr(h, "NumPart_Total", H5T_STD_U32LE, H5T_NATIVE_UINT, this_file, 6);
    write_attr(h, "NumPart_Total_HighWord", H5T_STD_U32LE, H5T_NATIVE_UINT, high_word, 6);
    write_attr(h, "MassTable", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, mass_table, 6);
    write_attr(h, "BoxSize", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.box_size.data(), 3);
    write_attr(h, "BoxLowerCorner", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.box_lower_corner.data(), 3);
    write_attr(h, "Periodic", H5T_STD_I32LE, H5T_NATIVE_INT, d.periodic.data(), 3);
    write_attr(h, "Scheme", d.scheme);
    // How readers (python/rsph_yt.py) tell our snapshots from GADGET's and SWIFT's.
    write_attr(h, "Code", std::string("rsph"));
    write_attr(h, "NumFilesPerSnapshot", 1);
    write_attr(h, "Redshift", 0.0);
    write_attr(h, "Omega0", 0.0);
    write_attr(h, "OmegaLambda", 0.0);  // zero tells yt's gadget frontend: not cosmological
    write_attr(h, "HubbleParam", 1.0);
    // GADGET-2 physics flags, all off: readers expecting the full header find them.
    for (const char* flag : {"Flag_Sfr", "Flag_Cooling", "Flag_Feedback", "Flag_StellarAge",
                             "Flag_Metals", "Flag_Entropy_ICs"})
        write_attr(h, flag, 0);
    write_attr(h, "Flag_DoublePrecision", 1);
}

void write_units(hid_t file, const UnitSystem& u) {
    Handle units = make_group(file, "Units");
    write_attr(units.get(), "Unit mass in cgs (U_M)", u.mass_cgs);
    write_attr(units.get(), "Unit length in cgs (U_L)", u.length_cgs);
    write_attr(units.get(), "Unit time in cgs (U_t)", u.time_cgs);
    write_attr(units.get(), "Unit current in cgs (U_I)", u.current_cgs);
    write_attr(units.get(), "Unit temperature in cgs (U_T)", u.temperature_cgs);
}

void write_particles(const SnapshotShare& share, hid_t file, const SnapshotData& d, const Rows& rows) {
    std::optional<Handle> part;
    phase(share, [&] { part.emplace(make_group(file, "PartType0")); });
    const hid_t g = part->get();
    auto dataset = [&](const char* name, hid_t file_type, hid_t mem_type, const void* data, hsize_t cols = 1) {
        write_dataset(share, g, name, file_type, mem_type, data, rows, cols);
    };
    auto scalar = [&](const char* name, const std::vector<double>& v) {
        dataset(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data());
    };
    dataset("Coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.coordinates.data(), 3);
    dataset("Velocities", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.velocities.data(), 3);
    scalar("Masses", d.masses);
    scalar("Densities", d.densities);
    scalar("Pressures", d.pressures);
    scalar("InternalEnergies", d.internal_energies);
    scalar("SmoothingLengths", d.smoothing_lengths);
    dataset("ParticleIDs", H5T_STD_U64LE, H5T_NATIVE_UINT64, d.ids.data());
    if (share.origin) dataset("Origin", H5T_STD_I32LE, H5T_NATIVE_INT32, d.origin.data());
    // yt's SPH field map knows only the GADGET-2 singular names; without SmoothingLength it
    // would also recompute h itself. Hard links alias the same data at no cost in size.
    phase(share, [&] {
        for (auto [alias, target] : {std::pair{"Density", "Densities"},
                                     std::pair{"SmoothingLength", "SmoothingLengths"},
                                     std::pair{"InternalEnergy", "InternalEnergies"}})
            check(H5Lcreate_hard(g, target, g, alias, H5P_DEFAULT, H5P_DEFAULT), "cannot create link", alias);
    });
}

}  // namespace

void write_snapshot(const std::filesystem::path& file, const SnapshotData& data) {
    write_snapshot(file, data, SnapshotShare::whole(data));
}

void write_snapshot(const std::filesystem::path& file, const SnapshotData& mine, const SnapshotShare& share) {
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    try {
        phase(share, [&] { check_sizes(mine, share.origin); });
        silence_hdf5_errors();
        {
            // The 1.10 file format: superblock, object headers and B-trees carry checksums that
            // libhdf5 verifies on every read, so a damaged metadata byte is refused before it is
            // decoded (the 1.8 default format has none). Every HDF5 >= 1.10 reads it.
            std::optional<Handle> access, transfer, f;
            Rows rows{share.offset, mine.size(), share.total, H5P_DEFAULT};
            phase(share, [&] {
                access.emplace(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create file access list");
                check(H5Pset_libver_bounds(access->get(), H5F_LIBVER_V110, H5F_LIBVER_V110),
                      "cannot set the file format version", tmp.string());
                if (share.use_mpi_io) {
                    transfer.emplace(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "cannot create transfer list");
                    share.use_mpi_io(access->get(), transfer->get());
                    rows.transfer = transfer->get();
                }
                f.emplace(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access->get()), H5Fclose,
                          "cannot create file", tmp.string());
            });
            phase(share, [&] {
                write_header(f->get(), mine, share.total);
                write_units(f->get(), mine.units);
            });
            write_particles(share, f->get(), mine, rows);
            // Closing flushes; a failure here means the file is incomplete.
            phase(share, [&] { f->close("cannot close (flush) file"); });
        }
        phase(share, [&] {
            if (!share.root) return;
            std::error_code ec;
            std::filesystem::rename(tmp, file, ec);
            if (ec) throw H5Failure("cannot rename " + tmp.string() + " onto it", ec.value());
        });
    } catch (const H5Failure& e) {
        std::error_code ignored;
        if (share.root) std::filesystem::remove(tmp, ignored);
        throw WriteError(file, e.what());
    } catch (...) {
        std::error_code ignored;
        if (share.root) std::filesystem::remove(tmp, ignored);
        throw;
    }
}

SnapshotData read_snapshot(const std::filesystem::path& file) {
    try {
        silence_hdf5_errors();
        Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                 "cannot open file");
        SnapshotData d;
        {
            Handle header = open_group(f.get(), "Header");
            const hid_t h = header.get();
            d.time = read_attr<double>(h, "Time", H5T_NATIVE_DOUBLE);
            d.dimension = read_attr<int>(h, "Dimension", H5T_NATIVE_INT);
            read_attr(h, "BoxSize", H5T_NATIVE_DOUBLE, d.box_size.data(), 3);
            // Absent from snapshots written before they were added: keep the defaults.
            if (H5Aexists(h, "BoxLowerCorner") > 0)
                read_attr(h, "BoxLowerCorner", H5T_NATIVE_DOUBLE, d.box_lower_corner.data(), 3);
            if (H5Aexists(h, "Periodic") > 0)
                read_attr(h, "Periodic", H5T_NATIVE_INT, d.periodic.data(), 3);
            d.scheme = read_string_attr(h, "Scheme");
        }
        {
            Handle units = open_group(f.get(), "Units");
            const hid_t u = units.get();
            d.units.mass_cgs = read_attr<double>(u, "Unit mass in cgs (U_M)", H5T_NATIVE_DOUBLE);
            d.units.length_cgs =
                read_attr<double>(u, "Unit length in cgs (U_L)", H5T_NATIVE_DOUBLE);
            d.units.time_cgs = read_attr<double>(u, "Unit time in cgs (U_t)", H5T_NATIVE_DOUBLE);
            d.units.current_cgs =
                read_attr<double>(u, "Unit current in cgs (U_I)", H5T_NATIVE_DOUBLE);
            d.units.temperature_cgs =
                read_attr<double>(u, "Unit temperature in cgs (U_T)", H5T_NATIVE_DOUBLE);
        }
        Handle part = open_group(f.get(), "PartType0");
        const hid_t g = part.get();
        // The particle count comes from the data itself; the header counts are for readers.
        const hsize_t n = dataset_rows(g, "ParticleIDs");
        d.ids = read_dataset<std::uint64_t>(g, "ParticleIDs", H5T_NATIVE_UINT64, n);
        d.coordinates = read_dataset<double>(g, "Coordinates", H5T_NATIVE_DOUBLE, n, 3);
        d.velocities = read_dataset<double>(g, "Velocities", H5T_NATIVE_DOUBLE, n, 3);
        d.masses = read_dataset<double>(g, "Masses", H5T_NATIVE_DOUBLE, n);
        d.densities = read_dataset<double>(g, "Densities", H5T_NATIVE_DOUBLE, n);
        d.pressures = read_dataset<double>(g, "Pressures", H5T_NATIVE_DOUBLE, n);
        d.internal_energies = read_dataset<double>(g, "InternalEnergies", H5T_NATIVE_DOUBLE, n);
        d.smoothing_lengths = read_dataset<double>(g, "SmoothingLengths", H5T_NATIVE_DOUBLE, n);
        if (has_link(g, "Origin"))
            d.origin = read_dataset<std::int32_t>(g, "Origin", H5T_NATIVE_INT32, n);
        return d;
    } catch (const std::exception& e) {
        throw std::runtime_error("rsph::io::read_snapshot(" + file.string() + "): " + e.what());
    }
}

}  // namespace rsph::io
