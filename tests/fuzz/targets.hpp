#pragma once
// Fuzz targets: the readers of untrusted input (the YAML case parser with --set overrides, the
// checkpoint reader, the snapshot reader), each a function of raw bytes. The deterministic
// mutation harness (harness.cpp, run in the suite) and the libFuzzer entry point (libfuzzer.cpp,
// RSPH_FUZZ=ON with clang) share them and their verdict.
//
// An input passes if the reader returns, or throws std::runtime_error (rsph::io::ParamError is
// one) with a non-empty one-line message that names the input's file. Any other exception
// (std::bad_alloc, std::length_error, std::out_of_range, nlohmann::json's own), a crash or a hang
// is a failure.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rsph::fuzz {

struct Target {
    std::string_view name;       // also the corpus folder: tests/fuzz/corpus/<name>
    std::string_view extension;  // of the corpus files and of the file the reader is given
    void (*run)(const std::uint8_t* data, std::size_t size);
    std::string (*source)();                 // the file name a good error message names
    std::vector<std::string> (*dictionary)();  // tokens for the mutator (and libFuzzer's -dict)
};

const std::vector<Target>& targets();
const Target* find_target(std::string_view name);

struct Verdict {
    bool pass = true;
    std::string text;  // a pass: the error message, if the input was refused; a failure: what went wrong
};
Verdict verdict(const Target& target, const std::uint8_t* data, std::size_t size);

// Where the file-reading targets write their input (default: a folder of this process under the
// system's temporary folder). Set it before the first input; it is created on demand.
void set_scratch_dir(const std::filesystem::path& dir);
const std::filesystem::path& scratch_dir();

// The YAML target's input: the case file, then optionally a line "#--set" (a YAML comment, so
// that the corpus files stay valid case files) and one override key=value per line.
inline constexpr std::string_view set_marker = "#--set\n";

}  // namespace rsph::fuzz
