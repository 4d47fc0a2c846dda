#include "io/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace rsph::io {

namespace {

std::string message(const std::string& source, const std::string& path, const std::string& what) {
    return source + ": key '" + path + "': " + what;
}

// yaml-cpp keeps an alias as a second reference to its anchor's node, so a short file of nested
// map aliases is a graph that flattening would expand to 2^40 keys: the walk stops at a budget of
// visited nodes and of flattened text far above any real case file (about 60 keys, 2 KiB).
struct FlattenBudget {
    std::size_t nodes = 0;
    std::size_t bytes = 0;
    static constexpr std::size_t max_nodes = 100000;
    static constexpr std::size_t max_bytes = 4u << 20;
};

void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& out,
             const std::string& source, FlattenBudget& budget) {
    if (++budget.nodes > FlattenBudget::max_nodes)
        throw ParamError(source + ": more than " + std::to_string(FlattenBudget::max_nodes) +
                         " keys and values once its YAML aliases are expanded");
    if (node.IsMap()) {
        for (const auto& kv : node) {
            const std::string key = kv.first.as<std::string>();
            flatten(kv.second, prefix.empty() ? key : prefix + "." + key, out, source, budget);
        }
    } else if (node.IsScalar() || node.IsNull()) {
        const std::string value = node.IsNull() ? std::string() : node.Scalar();
        budget.bytes += prefix.size() + value.size();
        if (budget.bytes > FlattenBudget::max_bytes)
            throw ParamError(source + ": more than " + std::to_string(FlattenBudget::max_bytes >> 20) +
                             " MiB of keys and values once its YAML aliases are expanded");
        // The same key twice (or nested and dotted forms of one key) is an error, not "last wins".
        if (!out.emplace(prefix, value).second) throw ParamError(message(source, prefix, "given more than once"));
    } else {
        throw ParamError(message(source, prefix, "expected a single value, got a list"));
    }
}

std::optional<double> parse_real(const std::string& s) {
    double v = 0.0;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (!s.empty() && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long> parse_integer(const std::string& s) {
    long v = 0;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (!s.empty() && *b == '+') ++b;
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e) return std::nullopt;
    return v;
}

std::optional<bool> parse_bool(const std::string& s) {
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    return std::nullopt;
}

std::string type_name(KeyType t) {
    switch (t) {
        case KeyType::real: return "a number";
        case KeyType::integer: return "an integer";
        case KeyType::string: return "a string";
        case KeyType::boolean: return "true or false";
    }
    return "?";
}

void check_bounds(const KeySpec& k, double v, const std::string& source) {
    if (k.min && (k.min_exclusive ? !(v > *k.min) : !(v >= *k.min)))
        throw ParamError(message(source, k.path, std::string("must be ") + (k.min_exclusive ? "> " : ">= ") +
                                                     number_text(*k.min) + " (got " + number_text(v) + ")"));
    if (k.max && !(v <= *k.max))
        throw ParamError(message(source, k.path, std::string("must be <= ") +
                                                     number_text(*k.max) + " (got " + number_text(v) + ")"));
}

std::string join(const std::vector<std::string>& v, const char* sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

}  // namespace

std::string number_text(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

const KeySpec* Schema::find(const std::string& path) const {
    for (const auto& k : keys)
        if (k.path == path) return &k;
    return nullptr;
}

namespace {
std::map<std::string, std::string> flatten_root(const YAML::Node& root, const std::string& source) {
    std::map<std::string, std::string> out;
    if (root.IsNull()) return out;
    if (!root.IsMap()) throw ParamError(source + ": the case file must be a map of keys");
    FlattenBudget budget;
    flatten(root, "", out, source, budget);
    return out;
}

// A case file is a few KiB; a larger one is not read at all.
constexpr std::uintmax_t max_case_file_bytes = 1u << 20;

void check_size(std::uintmax_t bytes, const std::string& source) {
    if (bytes > max_case_file_bytes)
        throw ParamError(source + ": " + std::to_string(bytes) + " bytes, more than the " +
                         std::to_string(max_case_file_bytes >> 20) + " MiB a case file may have");
}
}  // namespace

std::map<std::string, std::string> read_yaml_flat(const std::filesystem::path& file) {
    const std::string source = file.string();
    if (!std::filesystem::is_regular_file(file)) throw ParamError(source + ": no such case file");
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) throw ParamError(source + ": cannot read the case file: " + ec.message());
    check_size(size, source);
    try {
        return flatten_root(YAML::LoadFile(source), source);
    } catch (const YAML::Exception& ex) {
        throw ParamError(source + ": not valid YAML: " + ex.what());
    }
}

std::map<std::string, std::string> read_yaml_text(const std::string& text, const std::string& source) {
    check_size(text.size(), source);
    try {
        return flatten_root(YAML::Load(text), source);
    } catch (const YAML::Exception& ex) {
        throw ParamError(source + ": not valid YAML: " + ex.what());
    }
}

void apply_overrides(std::map<std::string, std::string>& raw, const std::vector<std::string>& overrides,
                     const std::string& source) {
    for (const auto& o : overrides) {
        const auto eq = o.find('=');
        if (eq == std::string::npos || eq == 0)
            throw ParamError(source + ": --set '" + o + "': expected key=value");
        raw[o.substr(0, eq)] = o.substr(eq + 1);
    }
}

std::string case_name(const std::map<std::string, std::string>& raw, const std::string& source) {
    auto it = raw.find("case");
    if (it == raw.end() || it->second.empty()) throw ParamError(message(source, "case", "missing required key"));
    return it->second;
}

Params validate(const std::map<std::string, std::string>& raw, const Schema& schema, const std::string& source) {
    for (const auto& [path, value] : raw)
        if (!schema.find(path))
            throw ParamError(message(source, path, "unknown key for case '" + schema.name +
                                                       "' (rsph run --help lists the keys)"));
    Params p;
    p.source = source;
    for (const auto& k : schema.keys) {
        auto it = raw.find(k.path);
        std::string value;
        if (it != raw.end()) {
            value = it->second;
            p.explicit_keys[k.path] = true;
        } else if (k.default_value) {
            value = *k.default_value;
        } else {
            throw ParamError(message(source, k.path, "missing required key"));
        }
        if (k.word && value == *k.word) {
            p.values[k.path] = value;
            continue;
        }
        switch (k.type) {
            case KeyType::real: {
                auto v = parse_real(value);
                if (!v) throw ParamError(message(source, k.path, "expected " + type_name(k.type) + ", got '" + value + "'"));
                check_bounds(k, *v, source);
                break;
            }
            case KeyType::integer: {
                auto v = parse_integer(value);
                if (!v) throw ParamError(message(source, k.path, "expected " + type_name(k.type) + ", got '" + value + "'"));
                check_bounds(k, static_cast<double>(*v), source);
                break;
            }
            case KeyType::boolean:
                if (!parse_bool(value))
                    throw ParamError(message(source, k.path, "expected " + type_name(k.type) + ", got '" + value + "'"));
                break;
            case KeyType::string: break;
        }
        if (!k.choices.empty()) {
            bool ok = false;
            for (const auto& c : k.choices) ok = ok || c == value;
            if (!ok)
                throw ParamError(message(source, k.path, "unknown value '" + value + "' (choose one of: " +
                                                             join(k.choices, ", ") + ")"));
        }
        p.values[k.path] = value;
    }
    return p;
}

double Params::real(const std::string& path) const {
    const std::string& value = values.at(path);
    const auto v = parse_real(value);
    if (!v) throw std::logic_error("key '" + path + "' is '" + value + "', not a number");
    return *v;
}
long Params::integer(const std::string& path) const { return *parse_integer(values.at(path)); }
const std::string& Params::string(const std::string& path) const { return values.at(path); }
bool Params::boolean(const std::string& path) const { return *parse_bool(values.at(path)); }

void Params::fail(const std::string& path, const std::string& what) const {
    throw ParamError(message(source, path, what));
}

nlohmann::json Params::to_json(const Schema& schema) const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& k : schema.keys) {
        switch (k.type) {
            case KeyType::real:
                if (k.word && string(k.path) == *k.word) j[k.path] = *k.word;
                else j[k.path] = real(k.path);
                break;
            case KeyType::integer: j[k.path] = integer(k.path); break;
            case KeyType::boolean: j[k.path] = boolean(k.path); break;
            case KeyType::string: j[k.path] = string(k.path); break;
        }
    }
    return j;
}

namespace {
// The allowed values of a key as one readable phrase: its choices, or its bounds.
std::string allowed(const KeySpec& k) {
    if (!k.choices.empty()) return join(k.choices, ", ");
    std::string a;
    if (k.min) a += std::string(k.min_exclusive ? "> " : ">= ") + number_text(*k.min);
    if (k.max) a += (a.empty() ? "" : ", ") + std::string("<= ") + number_text(*k.max);
    if (k.word) a += (a.empty() ? "" : ", ") + std::string("or ") + *k.word;
    return a.empty() ? "any" : a;
}
}  // namespace

std::string describe_schema(const Schema& schema) {
    std::ostringstream os;
    os << "Keys of case '" << schema.name << "' (dotted paths; nested YAML maps or --set key=value):\n";
    for (const auto& k : schema.keys) {
        os << "  " << k.path << " (" << type_name(k.type) << ") = "
           << (k.default_value ? (k.default_value->empty() ? "\"\"" : *k.default_value) : "REQUIRED");
        if (!k.choices.empty()) os << "  [" << join(k.choices, " | ") << "]";
        else if (k.min || k.max) os << "  (" << allowed(k) << ")";
        os << "\n      " << k.doc << "\n";
    }
    return os.str();
}

namespace {

std::string cell(std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

}  // namespace

std::string describe_schemas_markdown(const std::vector<const Schema*>& schemas, bool shared_only) {
    // One row per key path, in the order the schemas list them; a key that every case shares with
    // the same default, bounds and meaning is one row for all cases.
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::pair<const Schema*, const KeySpec*>>> rows;
    for (const Schema* s : schemas)
        for (const auto& k : s->keys) {
            if (!rows.count(k.path)) order.push_back(k.path);
            rows[k.path].emplace_back(s, &k);
        }
    std::ostringstream os;
    os << "| key | case | default | allowed | meaning |\n|---|---|---|---|---|\n";
    for (const auto& path : order) {
        const auto& r = rows[path];
        bool shared = r.size() == schemas.size();
        for (const auto& [s, k] : r)
            shared = shared && k->default_value == r.front().second->default_value &&
                     k->doc == r.front().second->doc && allowed(*k) == allowed(*r.front().second);
        const auto row = [&](const std::string& cases, const KeySpec& k) {
            const std::string def = k.default_value ? (k.default_value->empty() ? "\"\"" : *k.default_value) : "required";
            os << "| `" << k.path << "` | " << cases << " | " << cell(def) << " | " << cell(allowed(k)) << " | "
               << cell(k.doc) << " |\n";
        };
        if (shared) {
            row("all", *r.front().second);
        } else if (!shared_only) {
            for (const auto& [s, k] : r) row(s->name, *k);
        }
    }
    return os.str();
}

}  // namespace rsph::io
