#include "io/snapshot.hpp"

#include <hdf5.h>

#include <cstdlib>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/atomic_file.hpp"

namespace rsph::io {
namespace {

// Internal failure; the public functions prefix it with the file name. `err` is the errno of the
// system call that failed under HDF5, 0 where none did.
struct H5Failure : std::runtime_error {
    H5Failure(const std::string& what, int e = 0) : std::runtime_error(what), err(e) {}
    int err;
};

std::string describe(std::string_view what, std::string_view name) {
    std::string msg(what);
    if (!name.empty()) msg.append(" '").append(name).append("'");
    return msg;
}

[[noreturn]] void fail(std::string_view what, std::string_view name = {}) {
    throw H5Failure(describe(what, name));
}

struct Hdf5Reason {
    std::string text;  // the innermost (most specific) message, its first line
    int err = 0;       // the errno it reports, if any
};

// HDF5's account of the last failed call. Its file drivers put the errno of a failed system call
// into the message ("file write failed: time = <ctime, with its newline>, filename = ..., errno
// = 28, error message = 'No space left on device', ..."): that errno is the reason worth stating.
Hdf5Reason hdf5_reason() {
    Hdf5Reason reason;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
            auto& r = *static_cast<Hdf5Reason*>(out);
            if (!e->desc) return 0;
            const std::string_view desc = e->desc;
            if (r.text.empty()) r.text = desc.substr(0, desc.find('\n'));
            if (const auto at = desc.find("errno = "); r.err == 0 && at != std::string_view::npos)
                r.err = std::atoi(e->desc + at + 8);
            return 0;
        },
        &reason);
    H5Eclear2(H5E_DEFAULT);
    return reason;
}

// For a failed HDF5 call: `what` plus the system's reason where a system call failed, else HDF5's.
[[noreturn]] void fail_h5(std::string_view what, std::string_view name = {}) {
    std::string msg = describe(what, name);
    const Hdf5Reason reason = hdf5_reason();
    if (reason.err != 0)
        msg.append(": ").append(system_reason(reason.err));
    else if (!reason.text.empty())
        msg.append(": ").append(reason.text);
    throw H5Failure(msg, reason.err);
}

// Failures become exceptions, so HDF5's own stderr dump is only noise.
void silence_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// After a write that failed (a full disk), HDF5 1.10 keeps the file half-closed and crashes
// closing it again when the process exits (H5F__close_cb under H5_term_library, SIGSEGV). Every
// file here is closed explicitly, so the library's exit-time clean-up is not needed: it is turned
// off, before the library's first call initialises it.
[[maybe_unused]] const bool hdf5_exit_cleanup_off = [] { return H5dont_atexit() >= 0; }();

// Owns one HDF5 identifier; `close` is explicit where its failure matters (a file, a dataset).
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer closer, std::string_view what, std::string_view name = {})
        : id_(id), closer_(closer) {
        if (id_ < 0) fail_h5(what, name);
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id_ >= 0) closer_(id_);
    }
    hid_t get() const { return id_; }
    void close(std::string_view what, std::string_view name = {}) {
        const herr_t status = closer_(std::exchange(id_, H5I_INVALID_HID));
        if (status < 0) fail_h5(what, name);
    }

private:
    hid_t id_;
    Closer closer_;
};

void check(herr_t status, std::string_view what, std::string_view name = {}) {
    if (status < 0) fail_h5(what, name);
}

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

// cols == 1 writes a 1-D dataset of `rows` elements, otherwise rows x cols.
void write_dataset(hid_t group, const char* name, hid_t file_type, hid_t mem_type,
                   const void* data, hsize_t rows, hsize_t cols = 1) {
    Handle space = cols == 1 ? make_space({rows}) : make_space({rows, cols});
    Handle set(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose, "cannot create dataset", name);
    // Zero-size datasets need no write (and HDF5 rejects a null buffer).
    if (rows * cols > 0)
        check(H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              "cannot write dataset", name);
    // Closing writes the data HDF5 still buffers: a failure here loses it.
    set.close("cannot write dataset", name);
}

void check_sizes(const SnapshotData& d) {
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
    if (!d.origin.empty()) require(d.origin.size(), n, "origin");
    if (d.dimension < 1 || d.dimension > 3) fail("dimension must be 1, 2 or 3");
}

void write_header(hid_t file, const SnapshotData& d) {
    Handle header = make_group(file, "Header");
    const hid_t h = header.get();
    // GADGET-2 counts are 32-bit with the excess in a separate high word.
    const auto n = static_cast<std::uint64_t>(d.size());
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

void write_particles(hid_t file, const SnapshotData& d) {
    Handle part = make_group(file, "PartType0");
    const hid_t g = part.get();
    const hsize_t n = d.size();
    auto scalar = [&](const char* name, const std::vector<double>& v) {
        write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), n);
    };
    write_dataset(g, "Coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.coordinates.data(), n,
                  3);
    write_dataset(g, "Velocities", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, d.velocities.data(), n, 3);
    scalar("Masses", d.masses);
    scalar("Densities", d.densities);
    scalar("Pressures", d.pressures);
    scalar("InternalEnergies", d.internal_energies);
    scalar("SmoothingLengths", d.smoothing_lengths);
    write_dataset(g, "ParticleIDs", H5T_STD_U64LE, H5T_NATIVE_UINT64, d.ids.data(), n);
    if (!d.origin.empty())
        write_dataset(g, "Origin", H5T_STD_I32LE, H5T_NATIVE_INT32, d.origin.data(), n);
    // yt's SPH field map knows only the GADGET-2 singular names; without SmoothingLength it
    // would also recompute h itself. Hard links alias the same data at no cost in size.
    for (auto [alias, target] : {std::pair{"Density", "Densities"},
                                 std::pair{"SmoothingLength", "SmoothingLengths"},
                                 std::pair{"InternalEnergy", "InternalEnergies"}})
        check(H5Lcreate_hard(g, target, g, alias, H5P_DEFAULT, H5P_DEFAULT),
              "cannot create link", alias);
}

// ---- reading ----

bool has_link(hid_t loc, const char* name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

Handle open_group(hid_t parent, const char* name) {
    return {H5Gopen2(parent, name, H5P_DEFAULT), H5Gclose, "missing group", name};
}

// Reads an attribute of exactly n elements (scalar counts as 1), converting to mem_type.
void read_attr(hid_t loc, const char* name, hid_t mem_type, void* out, hssize_t n = 1) {
    Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, "missing attribute", name);
    Handle space(H5Aget_space(attr.get()), H5Sclose, "cannot read attribute space", name);
    if (H5Sget_simple_extent_npoints(space.get()) != n) fail("unexpected size of attribute", name);
    check(H5Aread(attr.get(), mem_type, out), "cannot read attribute", name);
}

template <class T>
T read_attr(hid_t loc, const char* name, hid_t mem_type) {
    T value{};
    read_attr(loc, name, mem_type, &value);
    return value;
}

std::string read_string_attr(hid_t loc, const char* name) {
    Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, "missing attribute", name);
    Handle type(H5Aget_type(attr.get()), H5Tclose, "cannot read attribute type", name);
    if (H5Tget_class(type.get()) != H5T_STRING) fail("attribute is not a string", name);
    if (H5Tis_variable_str(type.get()) > 0) {
        char* buf = nullptr;
        check(H5Aread(attr.get(), type.get(), &buf), "cannot read attribute", name);
        std::string s = buf ? buf : "";
        H5free_memory(buf);
        return s;
    }
    std::string s(H5Tget_size(type.get()), '\0');
    check(H5Aread(attr.get(), type.get(), s.data()), "cannot read attribute", name);
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
    return s;
}

// Reads a dataset whose shape must be rows x cols (cols == 1: 1-D).
template <class T>
std::vector<T> read_dataset(hid_t group, const char* name, hid_t mem_type, hsize_t rows,
                            hsize_t cols = 1) {
    Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, "missing dataset", name);
    Handle space(H5Dget_space(set.get()), H5Sclose, "cannot read dataspace", name);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    if (rank != (cols == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
        dims[0] != rows || (cols != 1 && dims[1] != cols))
        fail("unexpected shape of dataset", name);
    std::vector<T> out(rows * cols);
    if (!out.empty())
        check(H5Dread(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
              "cannot read dataset", name);
    return out;
}

hsize_t dataset_rows(hid_t group, const char* name) {
    Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, "missing dataset", name);
    Handle space(H5Dget_space(set.get()), H5Sclose, "cannot read dataspace", name);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 1 ||
        H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
        fail("unexpected shape of dataset", name);
    return dims[0];
}

}  // namespace

void write_snapshot(const std::filesystem::path& file, const SnapshotData& data) {
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    try {
        check_sizes(data);
        silence_hdf5_errors();
        {
            // The 1.10 file format: superblock, object headers and B-trees carry checksums that
            // libhdf5 verifies on every read, so a damaged metadata byte is refused before it is
            // decoded (the 1.8 default format has none). Every HDF5 >= 1.10 reads it.
            Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create file access list");
            check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110),
                  "cannot set the file format version", tmp.string());
            Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose,
                     "cannot create file", tmp.string());
            write_header(f.get(), data);
            write_units(f.get(), data.units);
            write_particles(f.get(), data);
            // Closing flushes; a failure here means the file is incomplete.
            f.close("cannot close (flush) file");
        }
        std::error_code ec;
        std::filesystem::rename(tmp, file, ec);
        if (ec) throw H5Failure("cannot rename " + tmp.string() + " onto it", ec.value());
    } catch (const H5Failure& e) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        // A failed system call (a full disk) is stated as the system states it; anything else as
        // the step that failed.
        throw WriteError(file, e.err != 0 ? system_reason(e.err) : e.what());
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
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
