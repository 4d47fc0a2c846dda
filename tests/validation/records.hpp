#pragma once
// Shared by the validation tests that hold the records of cases/results/ (which the Markdown
// tables are rendered from, cases/doc_blocks.py) to the runs that make them.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace rsph::test {

inline std::string record_path(const std::string& name) {
    return std::string(RSPH_SOURCE_DIR) + "/cases/results/" + name;
}

inline nlohmann::ordered_json read_record(const std::string& name) {
    std::ifstream in(record_path(name));
    REQUIRE_MESSAGE(in, "cases/results/" << name << " not found");
    return nlohmann::ordered_json::parse(in);
}

// RSPH_WRITE_RECORDS=1: the test writes its record instead of comparing with it.
inline bool writing_records() {
    const char* w = std::getenv("RSPH_WRITE_RECORDS");
    return w != nullptr && std::string(w) == "1";
}

inline void write_record(const std::string& name, const nlohmann::ordered_json& j) {
    std::ofstream out(record_path(name));
    REQUIRE_MESSAGE(out, "cannot write cases/results/" << name);
    out << j.dump(2) << '\n';
    MESSAGE("wrote cases/results/" << name);
}

// x with `digits` decimals, as the tables print it (Python's '%.Nf': the same correctly rounded digits).
inline std::string decimals(int digits, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);
    return buf;
}

}  // namespace rsph::test
