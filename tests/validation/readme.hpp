#pragma once
// Shared by the validation tests that hold README.md's numbers to the runs that make them: its
// Markdown tables and lines, and numbers printed the way the README's scripts print them.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rsph::test {

inline std::vector<std::string> readme_lines() {
    std::ifstream in(std::string(RSPH_SOURCE_DIR) + "/README.md");
    REQUIRE_MESSAGE(in, "README.md not found");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The cells of the first Markdown table after the line `heading` of README.md, row by row
// (the header and the |---| line skipped).
inline std::vector<std::vector<std::string>> readme_table(const std::string& heading) {
    const auto lines = readme_lines();
    std::size_t at = 0;
    while (at < lines.size() && lines[at] != heading) ++at;
    REQUIRE_MESSAGE(at < lines.size(), "README.md has no line " << heading);
    std::vector<std::vector<std::string>> rows;
    for (++at; at < lines.size(); ++at) {
        const std::string& line = lines[at];
        if (line.rfind("|", 0) != 0) {
            if (!rows.empty()) break;
            continue;
        }
        std::vector<std::string> cells;
        std::stringstream ss(line.substr(1));
        for (std::string cell; std::getline(ss, cell, '|');) {
            const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
            cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
        }
        rows.push_back(cells);
    }
    REQUIRE_MESSAGE(rows.size() > 2, "README.md: no table after " << heading);
    rows.erase(rows.begin(), rows.begin() + 2);
    return rows;
}

// Whether README.md holds `text` (on one line).
inline bool readme_says(const std::string& text) {
    for (const auto& line : readme_lines())
        if (line.find(text) != std::string::npos) return true;
    return false;
}

// x with `digits` decimals, as the README's scripts print it (Python's '%.Nf': the same correctly
// rounded digits).
inline std::string decimals(int digits, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);
    return buf;
}

}  // namespace rsph::test
