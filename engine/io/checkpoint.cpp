#include "io/checkpoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <system_error>

namespace rsph::io {

namespace fs = std::filesystem;

CheckpointError::CheckpointError(const fs::path& file, std::string reason)
    : ParamError(file.string() + ": " + reason), file_(file), reason_(std::move(reason)) {}

fs::path previous_checkpoint(const fs::path& file) {
    return file.parent_path() / (file.stem().string() + ".prev" + file.extension().string());
}

const nlohmann::json& CheckpointHeader::field(std::string_view key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) fail("header field '" + std::string(key) + "' is missing");
    return *it;
}

void CheckpointHeader::wrong_type(std::string_view key, const char* expected) const {
    const nlohmann::json& v = field(key);
    const std::string type = v.type_name();
    const bool vowel = type.find_first_of("aeiou") == 0;
    fail("header field '" + std::string(key) + "' is " + (v.is_null() ? "null" : (vowel ? "an " : "a ") + type) +
         ", not " + expected);
}

double CheckpointHeader::real(std::string_view key) const {
    const nlohmann::json& v = field(key);
    if (!v.is_number()) wrong_type(key, "a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail("header field '" + std::string(key) + "' is not a finite number");
    return d;
}

std::uint64_t CheckpointHeader::count(std::string_view key) const {
    const nlohmann::json& v = field(key);
    // (parsed, a non-negative integer is unsigned; built in code, it may be signed)
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
        wrong_type(key, "a non-negative integer");
    return v.get<std::uint64_t>();
}

std::string CheckpointHeader::string(std::string_view key) const {
    const nlohmann::json& v = field(key);
    if (!v.is_string()) wrong_type(key, "a string");
    return v.get<std::string>();
}

const nlohmann::json& CheckpointHeader::object(std::string_view key) const {
    const nlohmann::json& v = field(key);
    if (!v.is_object()) wrong_type(key, "an object");
    return v;
}

const nlohmann::json& CheckpointHeader::array(std::string_view key) const {
    const nlohmann::json& v = field(key);
    if (!v.is_array()) wrong_type(key, "an array");
    return v;
}

namespace detail {

namespace {

constexpr std::size_t preamble_bytes = sizeof checkpoint_magic + sizeof(std::uint64_t);
constexpr std::size_t checksum_bytes = sizeof(std::uint64_t);
// Deeper nesting than any header rsph writes (3 levels); bounds the recursion of comparing or
// printing a parsed value.
constexpr int header_depth_limit = 32;

std::string hex64(std::uint64_t v) {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
    return s;
}

bool parse_hex64(const std::string& s, std::uint64_t& v) {
    if (s.size() != 16 || s.find_first_not_of("0123456789abcdef") != std::string::npos) return false;
    v = std::stoull(s, nullptr, 16);
    return true;
}

std::string bytes_of(std::uint64_t v) { return std::string(reinterpret_cast<const char*>(&v), sizeof v); }

[[noreturn]] void refuse(const fs::path& file, const std::string& reason) { throw CheckpointError(file, reason); }

struct TooDeep {};

nlohmann::json parse_header(const fs::path& file, const std::string& text) {
    try {
        return nlohmann::json::parse(text, [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
            if (depth > header_depth_limit) throw TooDeep{};
            return true;
        });
    } catch (const TooDeep&) {
        throw CheckpointError(file, "header nests deeper than " + std::to_string(header_depth_limit) + " levels");
    } catch (const nlohmann::json::parse_error& e) {
        throw CheckpointError(file, "header is not valid JSON (at byte " + std::to_string(e.byte) + " of " +
                                        std::to_string(text.size()) + ")");
    } catch (const nlohmann::json::exception&) {  // a number out of range of double, e.g. 1e999
        throw CheckpointError(file, "header is not valid JSON (a number out of range)");
    }
}

}  // namespace

OpenedCheckpoint open_checkpoint(const fs::path& file, const ParticleLayout& layout) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (!fs::exists(status)) refuse(file, "missing");
    if (!fs::is_regular_file(status)) refuse(file, "not a regular file");
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) refuse(file, "cannot be read: " + ec.message());
    std::ifstream in(file, std::ios::binary);
    if (!in) refuse(file, std::string("cannot be opened: ") + std::strerror(errno));

    char preamble[preamble_bytes] = {};
    in.read(preamble, static_cast<std::streamsize>(std::min<std::uintmax_t>(size, preamble_bytes)));
    constexpr std::size_t family = sizeof checkpoint_magic - 1;  // "RSPHCKP", then the format's version
    if (size >= family && std::memcmp(preamble, checkpoint_magic, family) == 0 && size >= sizeof checkpoint_magic &&
        preamble[family] != checkpoint_magic[family])
        refuse(file, std::string("a checkpoint of format ") + preamble[family] + "; this build reads format " +
                    checkpoint_magic[family] + " (continue it with the build that wrote it)");
    if (size < sizeof checkpoint_magic || std::memcmp(preamble, checkpoint_magic, sizeof checkpoint_magic) != 0)
        refuse(file, "not an rsph checkpoint (it does not begin with " +
                    std::string(checkpoint_magic, sizeof checkpoint_magic) + ")");
    if (size < preamble_bytes + checksum_bytes)
        refuse(file, "truncated: " + std::to_string(size) + " bytes, less than the " +
                    std::to_string(preamble_bytes + checksum_bytes) + " of an empty header");
    std::uint64_t length = 0;
    std::memcpy(&length, preamble + sizeof checkpoint_magic, sizeof length);
    if (length > checkpoint_header_limit)
        refuse(file, "its header length " + std::to_string(length) + " bytes is over the limit of " +
                    std::to_string(checkpoint_header_limit >> 20) + " MiB");
    const std::uint64_t after_header = preamble_bytes + length + checksum_bytes;
    if (after_header > size)
        refuse(file, "truncated: its header of " + std::to_string(length) + " bytes needs " +
                    std::to_string(after_header) + " bytes, the file has " + std::to_string(size));

    std::string text(length, '\0');
    std::uint64_t stored = 0;
    in.read(text.data(), static_cast<std::streamsize>(length));
    in.read(reinterpret_cast<char*>(&stored), sizeof stored);
    if (!in) refuse(file, "could not read its header (it changed while being read?)");
    if (xxh64(text) != stored) refuse(file, "its header does not match its checksum (the file is damaged)");

    nlohmann::json j = parse_header(file, text);
    if (!j.is_object()) refuse(file, "its header is not a JSON object");
    CheckpointHeader header(file, std::move(j));
    const std::uint64_t dimension = header.count("dimension");
    if (dimension != static_cast<std::uint64_t>(layout.dimension))
        refuse(file, "written by a run in " + std::to_string(dimension) + "D; this case is " +
                    std::to_string(layout.dimension) + "D");
    const std::uint64_t particles = header.count("particles");

    const auto& names = Particles<1>::array_names;
    const nlohmann::json& sections = header.array("sections");
    if (sections.size() != names.size())
        refuse(file, "its header lists " + std::to_string(sections.size()) + " particle arrays; this build writes " +
                    std::to_string(names.size()));
    std::vector<std::uint64_t> checksums(names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
        const nlohmann::json& s = sections[k];
        const auto name = s.is_object() ? s.find("name") : s.end();
        const auto sum = s.is_object() ? s.find("xxh64") : s.end();
        if (name == s.end() || !name->is_string() || *name != names[k] || sum == s.end() || !sum->is_string() ||
            !parse_hex64(sum->get<std::string>(), checksums[k]))
            refuse(file, "entry " + std::to_string(k) + " of its header's sections is not {\"name\": \"" + names[k] +
                        "\", \"xxh64\": 16 hex digits}");
    }

    std::uint64_t per_particle = 0;
    for (const std::size_t b : layout.element_bytes) per_particle += b;
    const std::uint64_t data = size - after_header;
    // particles > data / per_particle first: particles * per_particle may not fit in 64 bits
    if (particles > data / per_particle)
        refuse(file, "its header's " + std::to_string(particles) + " particles need " + std::to_string(per_particle) +
                    " bytes each, more than the " + std::to_string(data) +
                    " bytes of particle arrays in the file (a wrong particle count, or a truncated file)");
    if (particles * per_particle != data)
        refuse(file, std::to_string(data - particles * per_particle) + " bytes after its last particle array (the " +
                    std::to_string(particles) + " particles of its header take " +
                    std::to_string(particles * per_particle) + ")");
    return {std::move(in), std::move(header), particles, std::move(checksums)};
}

std::string seal_header(nlohmann::json& meta, int dimension, std::size_t particles,
                        const std::vector<std::uint64_t>& checksums) {
    meta["dimension"] = dimension;
    meta["particles"] = particles;
    nlohmann::json sections = nlohmann::json::array();
    for (std::size_t k = 0; k < checksums.size(); ++k)
        sections.push_back({{"name", Particles<1>::array_names[k]}, {"xxh64", hex64(checksums[k])}});
    meta["sections"] = std::move(sections);
    // (invalid UTF-8 in a string, e.g. a file name, is written replaced rather than refused)
    return meta.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string checkpoint_preamble(std::string_view header) {
    return std::string(checkpoint_magic, sizeof checkpoint_magic) + bytes_of(header.size());
}

std::string header_checksum_bytes(std::string_view header) { return bytes_of(xxh64(header)); }

void keep_previous_checkpoint(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) return;
    const fs::path prev = previous_checkpoint(file);
    fs::rename(file, prev, ec);
    if (ec) throw WriteError(prev, ec.message());
}

std::string describe_particle(std::size_t index, std::uint64_t id) {
    return "particle " + std::to_string(index) + " (id " + std::to_string(id) + ")";
}

}  // namespace detail

void require_same_keys_but_t_end(const Params& params, const Schema& schema, const nlohmann::json& parameters,
                                 const fs::path& dir) {
    auto now = params.to_json(schema), then = parameters;
    // t_end may grow, and the limits only guard the machine: neither changes the physics.
    for (auto* keys : {&now, &then}) {
        keys->erase("t_end");
        for (auto it = keys->begin(); it != keys->end();)
            it = it.key().rfind("limits.", 0) == 0 ? keys->erase(it) : std::next(it);
    }
    if (now == then) return;
    std::string first;  // the first key (alphabetically) that differs, or that one side lacks
    for (const auto& [key, value] : now.items())
        if (!then.contains(key) || then.at(key) != value) {
            first = key;
            break;
        }
    if (first.empty())
        for (const auto& [key, value] : then.items())
            if (!now.contains(key)) {
                first = key;
                break;
            }
    auto shown = [&](const nlohmann::json& j) {
        return j.contains(first) ? j.at(first).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) : "absent";
    };
    const std::string here = shown(now), there = shown(then);
    throw ParamError(params.source + ": the case's keys differ from those of the run in " + dir.string() +
                     " (only t_end and limits.* may change on --restart): '" + first + "' is " + here + " here, " + there +
                     " there");
}

}  // namespace rsph::io
