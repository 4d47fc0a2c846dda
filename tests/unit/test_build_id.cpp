// The build ID that checkpoints and summary.json record is the executable's GNU build ID, the one
// `readelf -n` shows.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "io/build_id.hpp"

TEST_CASE("build_id is the executable's GNU build ID") {
    const std::string& id = rsph::io::build_id();
    REQUIRE(id != "unknown");
    CHECK(id.size() >= 16);
    CHECK(id.find_first_not_of("0123456789abcdef") == std::string::npos);
    CHECK(&rsph::io::build_id() == &id);  // computed once

    const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string cmd = "readelf -n '" + exe + "' 2>/dev/null";
    FILE* pipe = popen(cmd.c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string text;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) text.append(buf, n);
    const int status = pclose(pipe);
    if (status != 0) {
        MESSAGE("readelf not available: the ID is checked for its form only");
        return;
    }
    CHECK(text.find("Build ID: " + id) != std::string::npos);
}
