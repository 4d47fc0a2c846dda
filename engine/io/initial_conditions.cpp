#include "io/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "io/hdf5_util.hpp"
#include "io/params.hpp"

namespace rsph::io {
namespace {

using namespace h5;

// The HDF5 helpers' failures name the dataset or attribute; this adds the file and makes them
// the one-line ParamError of a bad input.
template <class F>
auto reading(const std::filesystem::path& file, F&& f) {
    try {
        silence_hdf5_errors();
        return f();
    } catch (const H5Failure& e) {
        throw ParamError(file.string() + ": initial conditions: " + e.what());
    }
}

int header_dimension(hid_t header) {
    if (H5Aexists(header, "Dimension") <= 0) return 3;
    const int d = read_attr<int>(header, "Dimension", H5T_NATIVE_INT);
    if (d < 1 || d > 3) fail("attribute /Header/Dimension must be 1, 2 or 3, not " + std::to_string(d));
    return d;
}

// Masses is the one scalar every IC file has; the other datasets must match its length.
hsize_t particle_count(hid_t file) { return dataset_rows(file, "/PartType0/Masses"); }

// Datasets are opened by their full path from the file, so that every message names it.
std::string path_of(const char* name) { return std::string("/PartType0/") + name; }

// A rows x 3 or rows x dimension dataset (rows in 1D), returned as rows x 3 (missing components 0).
std::vector<double> read_vectors(hid_t file, const char* name, hsize_t rows, int dimension) {
    const std::string path = path_of(name);
    Handle set(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "missing dataset", path);
    Handle space(H5Dget_space(set.get()), H5Sclose, "cannot read dataspace", path);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
        fail("dataset " + path + " must have shape (N, 3) or (N, " + std::to_string(dimension) + ")");
    const hsize_t cols = dims[1];
    if (dims[0] != rows || (cols != 3 && cols != static_cast<hsize_t>(dimension)))
        fail("dataset " + path + " has shape (" + std::to_string(dims[0]) +
             (rank == 2 ? ", " + std::to_string(cols) : std::string()) + "), expected (" + std::to_string(rows) +
             ", 3) or (" + std::to_string(rows) + ", " + std::to_string(dimension) + ")");
    std::vector<double> raw(rows * cols);
    check(H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "cannot read dataset", path);
    std::vector<double> out(rows * 3, 0.0);
    for (hsize_t i = 0; i < rows; ++i)
        for (hsize_t k = 0; k < cols; ++k) out[3 * i + k] = raw[cols * i + k];
    return out;
}

// A dataset of `rows` numbers.
template <class T>
std::vector<T> read_scalars(hid_t file, const char* name, hsize_t rows, hid_t mem_type) {
    const std::string path = path_of(name);
    if (!has_link(file, path.c_str())) fail("missing dataset", path);
    const hsize_t got = dataset_rows(file, path.c_str());
    if (got != rows)
        fail("dataset " + path + " has " + std::to_string(got) + " rows, /PartType0/Masses " + std::to_string(rows));
    return read_dataset<T>(file, path.c_str(), mem_type, rows);
}

// Every value finite (and > 0 where `positive`), else a failure naming the dataset and the row.
void check_values(const std::vector<double>& v, const char* name, bool positive) {
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]) || (positive && !(v[i] > 0.0)))
            fail("dataset /PartType0/" + std::string(name) + ": row " + std::to_string(positive ? i : i / 3) + " is " +
                 number_text(v[i]) + (positive ? ", must be finite and > 0" : ", must be finite"));
}

}  // namespace

InitialConditionsHeader read_initial_conditions_header(const std::filesystem::path& file) {
    return reading(file, [&] {
        Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "cannot open the file as HDF5");
        InitialConditionsHeader h;
        {
            Handle header = open_group(f.get(), "Header");
            h.dimension = header_dimension(header.get());
        }
        Handle part = open_group(f.get(), "PartType0");
        h.particles = particle_count(f.get());
        return h;
    });
}

InitialConditions read_initial_conditions(const std::filesystem::path& file) {
    return reading(file, [&] {
        Handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "cannot open the file as HDF5");
        InitialConditions ic;
        {
            Handle header = open_group(f.get(), "Header");
            const hid_t h = header.get();
            ic.dimension = header_dimension(h);
            if (H5Aexists(h, "BoxSize") <= 0) fail("missing attribute /Header/BoxSize");
            Handle attr(H5Aopen(h, "BoxSize", H5P_DEFAULT), H5Aclose, "cannot open attribute", "/Header/BoxSize");
            Handle space(H5Aget_space(attr.get()), H5Sclose, "cannot read attribute space", "/Header/BoxSize");
            const hssize_t n = H5Sget_simple_extent_npoints(space.get());
            if (n == 1) {
                const double l = read_attr<double>(h, "BoxSize", H5T_NATIVE_DOUBLE);
                ic.box_size = {l, l, l};
            } else if (n == 3) {
                read_attr(h, "BoxSize", H5T_NATIVE_DOUBLE, ic.box_size.data(), 3);
            } else {
                fail("attribute /Header/BoxSize must hold 1 or 3 numbers, not " + std::to_string(n));
            }
            for (int k = 0; k < ic.dimension; ++k)
                if (!std::isfinite(ic.box_size[k]) || !(ic.box_size[k] > 0.0))
                    fail("attribute /Header/BoxSize: component " + std::to_string(k) + " is " +
                         number_text(ic.box_size[k]) + ", must be finite and > 0");
            // An rsph snapshot records where its box starts and which axes wrap.
            if (H5Aexists(h, "BoxLowerCorner") > 0)
                read_attr(h, "BoxLowerCorner", H5T_NATIVE_DOUBLE, ic.box_lower_corner.data(), 3);
            if (H5Aexists(h, "Periodic") > 0) {
                std::array<int, 3> periodic{};
                read_attr(h, "Periodic", H5T_NATIVE_INT, periodic.data(), 3);
                ic.periodic = periodic;
            }
        }
        Handle part = open_group(f.get(), "PartType0");
        const hid_t g = f.get();
        const hsize_t n = particle_count(g);
        if (n == 0) fail("dataset /PartType0/Masses is empty: no particles");
        ic.masses = read_scalars<double>(g, "Masses", n, H5T_NATIVE_DOUBLE);
        check_values(ic.masses, "Masses", true);
        ic.coordinates = read_vectors(g, "Coordinates", n, ic.dimension);
        check_values(ic.coordinates, "Coordinates", false);
        ic.velocities = read_vectors(g, "Velocities", n, ic.dimension);
        check_values(ic.velocities, "Velocities", false);
        ic.internal_energies = read_scalars<double>(g, "InternalEnergy", n, H5T_NATIVE_DOUBLE);
        check_values(ic.internal_energies, "InternalEnergy", true);
        if (has_link(g, "/PartType0/SmoothingLength")) {
            ic.smoothing_lengths = read_scalars<double>(g, "SmoothingLength", n, H5T_NATIVE_DOUBLE);
            check_values(ic.smoothing_lengths, "SmoothingLength", true);
        }
        if (has_link(g, "/PartType0/ParticleIDs")) {
            ic.ids = read_scalars<std::uint64_t>(g, "ParticleIDs", n, H5T_NATIVE_UINT64);
            std::vector<std::uint64_t> sorted = ic.ids;
            std::sort(sorted.begin(), sorted.end());
            if (const auto d = std::adjacent_find(sorted.begin(), sorted.end()); d != sorted.end())
                fail("dataset /PartType0/ParticleIDs: the ID " + std::to_string(*d) + " appears more than once");
        }
        return ic;
    });
}

}  // namespace rsph::io
