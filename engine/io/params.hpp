#pragma once
// Case files: YAML read into dotted key paths, `--set key=value` overrides, and validation
// against a schema of every key (type, default, bounds, choices). Any problem is one ParamError
// naming the key and the file, raised before any work is done.
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rsph::io {

enum class KeyType { real, integer, string, boolean };

struct KeySpec {
    std::string path;
    KeyType type = KeyType::real;
    std::optional<std::string> default_value;  // none: required
    std::string doc;
    std::vector<std::string> choices;  // strings (or integers) allowed; empty: any
    std::optional<double> min;         // numeric bounds
    bool min_exclusive = false;
    std::optional<double> max;
    std::optional<std::string> word;  // a numeric key may also take this word (h_factor: auto)

    KeySpec&& one_of(std::vector<std::string> c) && { choices = std::move(c); return std::move(*this); }
    KeySpec&& greater_than(double v) && { min = v; min_exclusive = true; return std::move(*this); }
    KeySpec&& at_least(double v) && { min = v; min_exclusive = false; return std::move(*this); }
    KeySpec&& at_most(double v) && { max = v; return std::move(*this); }
    KeySpec&& or_word(std::string w) && { word = std::move(w); return std::move(*this); }
};

inline KeySpec key(std::string path, KeyType type, std::optional<std::string> default_value, std::string doc) {
    KeySpec k;
    k.path = std::move(path);
    k.type = type;
    k.default_value = std::move(default_value);
    k.doc = std::move(doc);
    return k;
}

struct Schema {
    std::string name;
    std::vector<KeySpec> keys;
    const KeySpec* find(const std::string& path) const;
};

// `text` with every control character escaped (\n, \t, \xNN), so that a message that quotes
// the user's input (a value, yaml-cpp's report of a bad character) stays one line.
inline std::string one_line(const std::string& text) {
    static const char hex[] = "0123456789abcdef";
    std::string out;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c != 0x7f) out += ch;
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
    return out;
}

class ParamError : public std::runtime_error {
public:
    explicit ParamError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

class Params {
public:
    std::string source;                         // file name, for messages
    std::map<std::string, std::string> values;  // every schema key, resolved

    double real(const std::string& path) const;  // throws std::logic_error on a key's word
    long integer(const std::string& path) const;
    const std::string& string(const std::string& path) const;
    bool boolean(const std::string& path) const;
    bool explicitly_set(const std::string& path) const { return explicit_keys.count(path) != 0; }

    // Raise a ParamError about `path` in this file.
    [[noreturn]] void fail(const std::string& path, const std::string& what) const;

    nlohmann::json to_json(const Schema& schema) const;  // typed values

    std::map<std::string, bool> explicit_keys;  // keys given in the file or by --set
};

// Read `file`, apply `overrides` ("a.b=value"), validate against the schema chosen by the file's
// `case` key via `schema_for` (which throws ParamError for an unknown case).
template <class SchemaFor>
Params load_params(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   SchemaFor&& schema_for);

// Implementation pieces (params.cpp).
std::map<std::string, std::string> read_yaml_flat(const std::filesystem::path& file);
std::map<std::string, std::string> read_yaml_text(const std::string& text, const std::string& source);
void apply_overrides(std::map<std::string, std::string>& raw, const std::vector<std::string>& overrides,
                     const std::string& source);
Params validate(const std::map<std::string, std::string>& raw, const Schema& schema, const std::string& source);
std::string case_name(const std::map<std::string, std::string>& raw, const std::string& source);
std::string describe_schema(const Schema& schema);  // for --help
// The shortest text that reads back as v (0.25, 5e+07, 4294967295): bounds and limits in messages.
std::string number_text(double v);
// Every key of the given cases as one Markdown table (`rsph keys --markdown`); shared_only: only
// the keys every case has alike (the README's table).
std::string describe_schemas_markdown(const std::vector<const Schema*>& schemas, bool shared_only = false);

// The same from YAML text (tests, generated variants).
template <class SchemaFor>
Params params_from_text(const std::string& text, const std::string& source, const std::vector<std::string>& overrides,
                        SchemaFor&& schema_for) {
    auto raw = read_yaml_text(text, source);
    apply_overrides(raw, overrides, source);
    const Schema& schema = schema_for(case_name(raw, source), source);
    return validate(raw, schema, source);
}

template <class SchemaFor>
Params load_params(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                   SchemaFor&& schema_for) {
    auto raw = read_yaml_flat(file);
    apply_overrides(raw, overrides, file.string());
    const Schema& schema = schema_for(case_name(raw, file.string()), file.string());
    return validate(raw, schema, file.string());
}

}  // namespace rsph::io
