// HDF5 snapshots and the XDMF index: exact round trip, empty snapshots, atomic writes, and an
// index that is well-formed XML pointing at datasets that really exist with the stated shape.
#include <doctest/doctest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/run_output.hpp"
#include "io/snapshot.hpp"
#include "io/xdmf.hpp"

namespace fs = std::filesystem;
using namespace rsph::io;

namespace {

// A fresh directory per test, removed afterwards.
struct TempDir {
    fs::path path;
    TempDir() {
        static std::atomic<int> counter{0};
        path = fs::temp_directory_path() /
               ("rsph_test_snapshot_" + std::to_string(::getpid()) + "_" +
                std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::vector<std::string> entries_of(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
}

// Bitwise, so NaN and -0.0 count as equal only to themselves.
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

SnapshotData sample(std::size_t n, bool with_origin) {
    SnapshotData d;
    d.time = 0.1 + 1e-17;
    d.dimension = 3;
    d.box_size = {1.5, 2.0, 0.25};
    d.box_lower_corner = {-0.75, 0.0, -1e-3};
    d.periodic = {1, 0, 1};
    d.scheme = "gsph2";
    d.units = UnitSystem::si();
    for (std::size_t i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) / 7.0;
        d.coordinates.insert(d.coordinates.end(), {s, -s * 3.0, 1.0 / (1.0 + s)});
        d.velocities.insert(d.velocities.end(), {std::sin(s), -0.0, 1e-310});
        d.masses.push_back(1.0 / 3.0 + s);
        d.densities.push_back(std::numeric_limits<double>::max() * (i % 2));
        d.pressures.push_back(i == 1 ? std::numeric_limits<double>::quiet_NaN() : s * s);
        d.internal_energies.push_back(std::numeric_limits<double>::denorm_min() + s);
        d.smoothing_lengths.push_back(0.01 * (i + 1));
        d.ids.push_back(std::numeric_limits<std::uint64_t>::max() - i);
        if (with_origin) d.origin.push_back(i % 2 == 0 ? -1 : 1 << 30);
    }
    return d;
}

void check_equal(const SnapshotData& a, const SnapshotData& b) {
    CHECK(std::memcmp(&a.time, &b.time, sizeof a.time) == 0);
    CHECK(a.dimension == b.dimension);
    CHECK(a.box_size == b.box_size);
    CHECK(a.box_lower_corner == b.box_lower_corner);
    CHECK(a.periodic == b.periodic);
    CHECK(a.scheme == b.scheme);
    CHECK(a.units == b.units);
    CHECK(a.size() == b.size());
    CHECK(same_bits(a.coordinates, b.coordinates));
    CHECK(same_bits(a.velocities, b.velocities));
    CHECK(same_bits(a.masses, b.masses));
    CHECK(same_bits(a.densities, b.densities));
    CHECK(same_bits(a.pressures, b.pressures));
    CHECK(same_bits(a.internal_energies, b.internal_energies));
    CHECK(same_bits(a.smoothing_lengths, b.smoothing_lengths));
    CHECK(same_bits(a.ids, b.ids));
    CHECK(same_bits(a.origin, b.origin));
}

// Minimal raw HDF5 access, to check what other readers (yt, ParaView) will see.
struct H5File {
    hid_t id;
    explicit H5File(const fs::path& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
    ~H5File() {
        if (id >= 0) H5Fclose(id);
    }
};

bool has_attr(hid_t file, const char* group, const char* name) {
    return H5Aexists_by_name(file, group, name, H5P_DEFAULT) > 0;
}

std::vector<unsigned> uint_attr(hid_t file, const char* group, const char* name) {
    std::vector<unsigned> v(6, 12345u);
    const hid_t a = H5Aopen_by_name(file, group, name, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(a >= 0);
    const hid_t s = H5Aget_space(a);
    CHECK(H5Sget_simple_extent_npoints(s) == 6);
    H5Sclose(s);
    CHECK(H5Aread(a, H5T_NATIVE_UINT, v.data()) >= 0);
    H5Aclose(a);
    return v;
}

std::string string_attr(hid_t file, const char* group, const char* name) {
    const hid_t a = H5Aopen_by_name(file, group, name, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(a >= 0);
    const hid_t t = H5Aget_type(a);
    std::string s(H5Tget_size(t), '\0');
    CHECK(H5Aread(a, t, s.data()) >= 0);
    H5Tclose(t);
    H5Aclose(a);
    return s.substr(0, s.find('\0'));
}

// Dimensions of a dataset, or empty if it does not exist.
std::vector<hsize_t> dataset_dims(const fs::path& file, const std::string& path) {
    H5File f(file);
    if (f.id < 0 || H5Lexists(f.id, path.c_str(), H5P_DEFAULT) <= 0) return {};
    const hid_t d = H5Dopen2(f.id, path.c_str(), H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return dims;
}

const char* const kHeaderAttrs[] = {
    "Time", "Dimension", "NumPart_ThisFile", "NumPart_Total", "NumPart_Total_HighWord",
    "MassTable", "BoxSize", "BoxLowerCorner", "Periodic", "Scheme", "Code",
    "NumFilesPerSnapshot", "Redshift", "Omega0", "OmegaLambda", "HubbleParam", "Flag_Sfr",
    "Flag_Cooling", "Flag_Feedback", "Flag_StellarAge", "Flag_Metals", "Flag_Entropy_ICs",
    "Flag_DoublePrecision"};
const char* const kUnitAttrs[] = {"Unit mass in cgs (U_M)", "Unit length in cgs (U_L)",
                                  "Unit time in cgs (U_t)", "Unit current in cgs (U_I)",
                                  "Unit temperature in cgs (U_T)"};

// Tag balance of a small XML document: enough to catch a truncated or mis-nested index.
bool well_formed_xml(const std::string& s, std::string& why) {
    auto fail = [&why](std::string reason) {
        why = std::move(reason);
        return false;
    };
    std::vector<std::string> open;
    std::size_t i = 0;
    bool root_seen = false;
    while ((i = s.find('<', i)) != std::string::npos) {
        if (s.compare(i, 4, "<!--") == 0) {
            const std::size_t end = s.find("-->", i + 4);
            if (end == std::string::npos) return fail("unterminated comment");
            i = end + 3;
            continue;
        }
        const std::size_t end = s.find('>', i);
        if (end == std::string::npos) return fail("unterminated tag");
        const std::string tag = s.substr(i + 1, end - i - 1);
        i = end + 1;
        if (tag.empty()) return fail("empty tag");
        if (tag[0] == '?' || tag[0] == '!') continue;  // declaration, DOCTYPE
        if (tag[0] == '/') {
            if (open.empty() || open.back() != tag.substr(1))
                return fail("mismatched </" + tag.substr(1) + ">");
            open.pop_back();
            continue;
        }
        if (std::count(tag.begin(), tag.end(), '"') % 2 != 0)
            return fail("unbalanced quotes in <" + tag + ">");
        if (open.empty() && root_seen) return fail("second root element");
        root_seen = true;
        if (tag.back() != '/') open.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
    }
    if (!open.empty()) return fail("unclosed <" + open.back() + ">");
    return root_seen || fail("no root element");
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

TEST_CASE("snapshot round trip is bitwise exact and carries the GADGET/SWIFT header") {
    TempDir dir;
    const fs::path file = dir.path / "snapshot_0007.h5";
    const SnapshotData in = sample(5, true);
    write_snapshot(file, in);

    check_equal(in, read_snapshot(file));

    H5File f(file);
    REQUIRE(f.id >= 0);
    for (const char* name : kHeaderAttrs) {
        INFO("Header attribute " << name);
        CHECK(has_attr(f.id, "Header", name));
    }
    for (const char* name : kUnitAttrs) {
        INFO("Units attribute " << name);
        CHECK(has_attr(f.id, "Units", name));
    }
    // rsph_yt's frontend claims a file by this, and yt's GADGET/SWIFT ones must not read "SWIFT".
    CHECK(string_attr(f.id, "Header", "Code") == "rsph");
    CHECK(uint_attr(f.id, "Header", "NumPart_ThisFile") == std::vector<unsigned>{5, 0, 0, 0, 0, 0});
    CHECK(uint_attr(f.id, "Header", "NumPart_Total") == std::vector<unsigned>{5, 0, 0, 0, 0, 0});
    CHECK(uint_attr(f.id, "Header", "NumPart_Total_HighWord") ==
          std::vector<unsigned>{0, 0, 0, 0, 0, 0});
    CHECK(dataset_dims(file, "/PartType0/Coordinates") == std::vector<hsize_t>{5, 3});
    CHECK(dataset_dims(file, "/PartType0/Origin") == std::vector<hsize_t>{5});
    // GADGET-2 aliases for yt's field map.
    CHECK(dataset_dims(file, "/PartType0/Density") == std::vector<hsize_t>{5});
    CHECK(dataset_dims(file, "/PartType0/SmoothingLength") == std::vector<hsize_t>{5});
    CHECK(dataset_dims(file, "/PartType0/InternalEnergy") == std::vector<hsize_t>{5});
}

TEST_CASE("snapshot without origin has no Origin dataset") {
    TempDir dir;
    const fs::path file = dir.path / "s.h5";
    const SnapshotData in = sample(3, false);
    write_snapshot(file, in);
    CHECK(dataset_dims(file, "/PartType0/Origin").empty());
    const SnapshotData out = read_snapshot(file);
    CHECK(out.origin.empty());
    check_equal(in, out);
}

TEST_CASE("empty snapshot (N = 0) writes and reads back") {
    TempDir dir;
    const fs::path file = dir.path / "empty.h5";
    SnapshotData in = sample(0, false);
    in.dimension = 1;
    in.scheme = "";
    write_snapshot(file, in);
    const SnapshotData out = read_snapshot(file);
    CHECK(out.size() == 0);
    check_equal(in, out);
    CHECK(dataset_dims(file, "/PartType0/Coordinates") == std::vector<hsize_t>{0, 3});
    CHECK(dataset_dims(file, "/PartType0/Masses") == std::vector<hsize_t>{0});
    H5File f(file);
    CHECK(uint_attr(f.id, "Header", "NumPart_Total") == std::vector<unsigned>{0, 0, 0, 0, 0, 0});
}

TEST_CASE("snapshot writes are atomic") {
    TempDir dir;
    const fs::path file = dir.path / "snapshot_0000.h5";

    SUBCASE("no .tmp remains, and a stale one from a killed run is replaced") {
        std::ofstream(dir.path / "snapshot_0000.h5.tmp") << "half-written garbage";
        write_snapshot(file, sample(4, false));
        CHECK(entries_of(dir.path) == std::vector<std::string>{"snapshot_0000.h5"});
        CHECK(read_snapshot(file).size() == 4);
    }
    SUBCASE("a non-existent directory throws, naming the file, and leaves nothing") {
        const fs::path missing = dir.path / "no_such_dir" / "snapshot_0000.h5";
        CHECK_THROWS_WITH_AS(write_snapshot(missing, sample(2, false)),
                             doctest::Contains(missing.string().c_str()), std::runtime_error);
        CHECK_FALSE(fs::exists(dir.path / "no_such_dir"));
        CHECK(entries_of(dir.path).empty());
    }
    SUBCASE("a failed write leaves the previous snapshot untouched") {
        write_snapshot(file, sample(4, true));
        SnapshotData bad = sample(3, false);
        bad.masses.pop_back();
        CHECK_THROWS_AS(write_snapshot(file, bad), std::runtime_error);
        CHECK(entries_of(dir.path) == std::vector<std::string>{"snapshot_0000.h5"});
        check_equal(read_snapshot(file), sample(4, true));
    }
    SUBCASE("a failed rename removes the .tmp") {
        fs::create_directories(file / "occupied");  // a non-empty directory cannot be replaced
        CHECK_THROWS_AS(write_snapshot(file, sample(2, false)), std::runtime_error);
        CHECK_FALSE(fs::exists(dir.path / "snapshot_0000.h5.tmp"));
    }
}

TEST_CASE("read_snapshot reports the file on failure") {
    TempDir dir;
    const fs::path missing = dir.path / "missing.h5";
    CHECK_THROWS_WITH_AS(read_snapshot(missing), doctest::Contains(missing.string().c_str()),
                         std::runtime_error);
    const fs::path junk = dir.path / "junk.h5";
    std::ofstream(junk) << "not hdf5";
    CHECK_THROWS_AS(read_snapshot(junk), std::runtime_error);
}

TEST_CASE("XDMF index is well-formed and names every snapshot and field") {
    TempDir dir;
    const std::vector<XdmfEntry> entries = {
        {"snapshot_0000.h5", 0.0, 6, 3, true},
        {"snapshot_0001.h5", 0.25, 5, 3, false},
        {"snapshot_0002.h5", 0.5, 0, 3, false},  // empty: only named in a comment
    };
    write_snapshot(dir.path / entries[0].file_name, sample(6, true));
    write_snapshot(dir.path / entries[1].file_name, sample(5, false));
    write_snapshot(dir.path / entries[2].file_name, sample(0, false));
    const fs::path xmf = dir.path / "snapshots.xmf";
    write_xdmf(xmf, entries);
    CHECK_FALSE(fs::exists(dir.path / "snapshots.xmf.tmp"));

    const std::string text = slurp(xmf);
    std::string why;
    CHECK_MESSAGE(well_formed_xml(text, why), why);
    CHECK(text.find("CollectionType=\"Temporal\"") != std::string::npos);
    CHECK(text.find("TopologyType=\"Polyvertex\"") != std::string::npos);
    CHECK(text.find("GeometryType=\"XYZ\"") != std::string::npos);
    CHECK(text.find("<Time Value=\"0.25\"/>") != std::string::npos);

    const char* const fields[] = {"Coordinates", "Velocities", "Masses", "Densities",
                                  "Pressures", "InternalEnergies", "SmoothingLengths",
                                  "ParticleIDs"};
    for (const XdmfEntry& e : entries) {
        for (const char* field : fields) {
            const std::string ref = e.file_name + ":/PartType0/" + field;
            INFO(ref);
            CHECK((text.find(ref) != std::string::npos) == (e.n > 0));
        }
        const std::string origin = e.file_name + ":/PartType0/Origin";
        CHECK((text.find(origin) != std::string::npos) == e.has_origin);
        CHECK(text.find(e.file_name) != std::string::npos);
    }
    CHECK(text.find("<Attribute Name=\"Velocities\" AttributeType=\"Vector\"") !=
          std::string::npos);

    // Every DataItem points at a dataset that exists with exactly the declared dimensions.
    int items = 0;
    for (std::size_t at = 0; (at = text.find("<DataItem Dimensions=\"", at)) != std::string::npos;
         ++items) {
        at += std::strlen("<DataItem Dimensions=\"");
        std::vector<hsize_t> declared;
        std::istringstream dims(text.substr(at, text.find('"', at) - at));
        for (hsize_t v; dims >> v;) declared.push_back(v);
        const std::size_t body = text.find('>', at) + 1;
        const std::string ref = text.substr(body, text.find("</DataItem>", body) - body);
        const std::size_t colon = ref.find(':');
        INFO(ref);
        REQUIRE(colon != std::string::npos);
        CHECK(dataset_dims(dir.path / ref.substr(0, colon), ref.substr(colon + 1)) == declared);
    }
    CHECK(items == 9 + 8);  // 8 fields each, plus Origin in the first
}

TEST_CASE("XDMF write is atomic") {
    TempDir dir;
    const fs::path missing = dir.path / "nope" / "snapshots.xmf";
    CHECK_THROWS_WITH_AS(write_xdmf(missing, {}), doctest::Contains(missing.string().c_str()),
                         std::runtime_error);
    CHECK(entries_of(dir.path).empty());

    const fs::path xmf = dir.path / "snapshots.xmf";
    write_xdmf(xmf, {{"a.h5", 1.0, 2, 1, false}});
    write_xdmf(xmf, {{"a.h5", 1.0, 2, 1, false}, {"b.h5", 2.0, 3, 1, false}});
    CHECK(entries_of(dir.path) == std::vector<std::string>{"snapshots.xmf"});
    CHECK(slurp(xmf).find("b.h5:/PartType0/Masses") != std::string::npos);
}

TEST_CASE("a run's output folder holds only that run's files") {
    TempDir t;
    const auto touch = [&](const std::string& name) { std::ofstream(t.path / name) << "old"; };
    const std::vector<std::string> previous{"snapshot_0000.h5", "snapshot_0001.h5", "snapshot_0002.h5",
                                            "snapshot_0010.h5", "snapshot_0003.h5.tmp", "snapshots.xmf",
                                            "summary.json",     "checkpoint.bin",   "jet_front.csv",
                                            "exact.csv",        "summary.json.tmp"};
    const std::vector<std::string> foreign{"notes.txt", "snapshot_final.h5", "snapshot_0001.h5.bak", "my_exact.csv"};
    const auto names = [&] {
        std::vector<std::string> v;
        for (const auto& e : fs::directory_iterator(t.path)) v.push_back(e.path().filename().string());
        std::sort(v.begin(), v.end());
        return v;
    };
    const auto sorted = [](std::vector<std::string> v) {
        std::sort(v.begin(), v.end());
        return v;
    };
    SUBCASE("a fresh run removes the previous run's files, no one else's") {
        for (const auto& f : previous) touch(f);
        for (const auto& f : foreign) touch(f);
        const RunOutput out = open_run_output(t.path, nlohmann::json::array(), false);
        CHECK(out.entries().empty());
        std::vector<std::string> kept = foreign;
        kept.push_back(FolderLock::file_name);  // the folder's lock (test_folder_lock.cpp)
        CHECK(names() == sorted(kept));
    }
    SUBCASE("a continued run keeps its checkpoint's series and drops the snapshots after it") {
        for (const auto& f : previous) touch(f);
        for (const auto& f : foreign) touch(f);
        nlohmann::json series = nlohmann::json::array();
        series.push_back({"snapshot_0000.h5", 0.0, 10, 1, false});
        series.push_back({"snapshot_0001.h5", 0.1, 10, 1, false});
        const RunOutput out = open_run_output(t.path, series, true);
        CHECK(out.entries().size() == 2);
        std::vector<std::string> kept = foreign;
        for (const char* f : {"snapshot_0000.h5", "snapshot_0001.h5", "snapshots.xmf", "summary.json", "checkpoint.bin",
                              "jet_front.csv", "exact.csv", "summary.json.tmp", FolderLock::file_name})
            kept.push_back(f);
        CHECK(names() == sorted(kept));
    }
    SUBCASE("a folder that does not exist yet is created") {
        const RunOutput out = open_run_output(t.path / "a" / "b", nlohmann::json::array(), false);
        CHECK(fs::is_directory(t.path / "a" / "b"));
    }
}
