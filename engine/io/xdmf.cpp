#include "io/xdmf.hpp"

#include <charconv>
#include <sstream>

#include "io/atomic_file.hpp"

namespace rsph::io {
namespace {

std::string xml_escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

// Shortest text that reads back to the same double, so XDMF times match the snapshots.
std::string format_double(double x) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, res.ptr);
}

struct Field {
    const char* name;
    const char* number_type;
    int precision;
    bool vector;
};

// Dataset names and on-disk types of /PartType0 as written by write_snapshot.
constexpr Field kFields[] = {
    {"Velocities", "Float", 8, true},       {"Masses", "Float", 8, false},
    {"Densities", "Float", 8, false},       {"Pressures", "Float", 8, false},
    {"InternalEnergies", "Float", 8, false}, {"SmoothingLengths", "Float", 8, false},
    // Stored as uint64, but ParaView 5.11 (both XDMF readers) reads "UInt" 8 as uint32 and
    // saturates; "Int" 8 is exact below 2^63 and HDF5 converts on read.
    {"ParticleIDs", "Int", 8, false},
};
constexpr Field kOrigin = {"Origin", "Int", 4, false};

void write_item(std::ostream& os, const std::string& file, const Field& f, std::size_t n,
                const char* indent) {
    os << indent << "<DataItem Dimensions=\"" << n << (f.vector ? " 3" : "")
       << "\" NumberType=\"" << f.number_type << "\" Precision=\"" << f.precision
       << "\" Format=\"HDF\">" << file << ":/PartType0/" << f.name << "</DataItem>\n";
}

void write_attribute(std::ostream& os, const std::string& file, const Field& f, std::size_t n) {
    os << "        <Attribute Name=\"" << f.name << "\" AttributeType=\""
       << (f.vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n";
    write_item(os, file, f, n, "          ");
    os << "        </Attribute>\n";
}

// ParaView 5.11's XDMF readers fail (XDMFReader) or crash (Xdmf3Reader*) on zero-length
// arrays, so an empty snapshot stays out of the collection and is only named in a comment.
void write_empty(std::ostream& os, const XdmfEntry& e) {
    std::string name = e.file_name;
    for (std::size_t i; (i = name.find("--")) != std::string::npos;) name.replace(i, 2, "- -");
    os << "      <!-- " << xml_escape(name) << " (time " << format_double(e.time)
       << ") has no particles: left out -->\n";
}

void write_grid(std::ostream& os, const XdmfEntry& e) {
    if (e.n == 0) return write_empty(os, e);
    const std::string file = xml_escape(e.file_name);
    os << "      <Grid Name=\"" << file << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << format_double(e.time) << "\"/>\n"
       << "        <Information Name=\"Dimension\" Value=\"" << e.dimension << "\"/>\n"
       << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.n
       << "\" NodesPerElement=\"1\"/>\n";
    // Coordinates are always stored with three components (unused ones zero), hence XYZ.
    os << "        <Geometry GeometryType=\"XYZ\">\n";
    write_item(os, file, {"Coordinates", "Float", 8, true}, e.n, "          ");
    os << "        </Geometry>\n";
    for (const Field& f : kFields) write_attribute(os, file, f, e.n);
    if (e.has_origin) write_attribute(os, file, kOrigin, e.n);
    os << "      </Grid>\n";
}

}  // namespace

void write_xdmf(const std::filesystem::path& xmf_file, const std::vector<XdmfEntry>& entries) {
    std::ostringstream os;
    os << "<?xml version=\"1.0\" ?>\n"
       << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
       << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
       << "  <Domain>\n"
       << "    <Grid Name=\"snapshots\" GridType=\"Collection\" "
          "CollectionType=\"Temporal\">\n";
    for (const XdmfEntry& e : entries) write_grid(os, e);
    os << "    </Grid>\n"
       << "  </Domain>\n"
       << "</Xdmf>\n";
    write_text_atomic(xmf_file, os.str());
}

}  // namespace rsph::io
