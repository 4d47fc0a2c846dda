// libFuzzer entry point for one target of targets.hpp (RSPH_FUZZ_TARGET, set by tests/CMakeLists.txt):
// a failing verdict aborts, so that libFuzzer saves the input as a crash.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "targets.hpp"

namespace {

const rsph::fuzz::Target& target() {
    static const rsph::fuzz::Target* t = rsph::fuzz::find_target(RSPH_FUZZ_TARGET);
    if (!t) std::abort();
    return *t;
}

void remove_scratch() {
    std::error_code ec;
    std::filesystem::remove_all(rsph::fuzz::scratch_dir(), ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)rsph::fuzz::scratch_dir();
    std::atexit(remove_scratch);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto v = rsph::fuzz::verdict(target(), data, size);
    if (!v.pass) {
        std::fprintf(stderr, "rsph fuzz target %s: %s\n", RSPH_FUZZ_TARGET, v.text.c_str());
        std::abort();
    }
    return 0;
}
