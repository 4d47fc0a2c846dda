#pragma once
// Output files written whole or not at all: each is written under FILE.tmp and renamed onto FILE,
// so the final name only ever holds a complete file, and a failure to write it (a full disk, a
// file-size limit, a read-only folder) is one WriteError naming the file and the system's reason.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rsph::io {

// what() is "FILE: REASON", e.g. "out/run/snapshot_0003.h5: No space left on device".
class WriteError : public std::runtime_error {
public:
    WriteError(std::filesystem::path file, std::string reason);
    const std::filesystem::path& file() const noexcept { return file_; }
    const std::string& reason() const noexcept { return reason_; }

private:
    std::filesystem::path file_;
    std::string reason_;
};

// The system's text for an errno value ("No space left on device").
std::string system_reason(int err);

// FILE.tmp, opened for writing; commit() closes it (a failed close is a failed write too: NFS
// reports some write errors only there) and renames it onto FILE. Destroyed before commit() (a
// failure, or an exception on the way) it removes FILE.tmp. Every failure throws WriteError naming
// FILE.
class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path file);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    void write(const void* data, std::size_t bytes);
    void write(std::string_view text) { write(text.data(), text.size()); }
    void commit();

private:
    [[noreturn]] void fail(int err);

    std::filesystem::path file_, tmp_;
    int fd_ = -1;
};

void write_text_atomic(const std::filesystem::path& file, std::string_view text);

}  // namespace rsph::io
