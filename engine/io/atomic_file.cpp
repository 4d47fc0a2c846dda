#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>
#include <utility>

namespace rsph::io {

WriteError::WriteError(std::filesystem::path file, std::string reason)
    : std::runtime_error(file.string() + ": " + reason), file_(std::move(file)), reason_(std::move(reason)) {}

std::string system_reason(int err) { return std::error_code(err, std::generic_category()).message(); }

AtomicFile::AtomicFile(std::filesystem::path file) : file_(std::move(file)), tmp_(file_.string() + ".tmp") {
    // O_TRUNC: a .tmp left by a killed run is replaced
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw WriteError(file_, system_reason(errno));
}

AtomicFile::~AtomicFile() {
    if (fd_ < 0) return;
    ::close(fd_);
    ::unlink(tmp_.c_str());
}

void AtomicFile::fail(int err) {
    if (fd_ >= 0) ::close(std::exchange(fd_, -1));
    ::unlink(tmp_.c_str());
    throw WriteError(file_, system_reason(err));
}

void AtomicFile::write(const void* data, std::size_t bytes) {
    const char* p = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t n = ::write(fd_, p, bytes);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail(errno);
        }
        if (n == 0) fail(EIO);  // no progress on a regular file: never retried forever
        p += n;
        bytes -= static_cast<std::size_t>(n);
    }
}

void AtomicFile::commit() {
    // Linux closes the descriptor even when close() is interrupted: only a real error fails
    if (::close(std::exchange(fd_, -1)) != 0 && errno != EINTR) fail(errno);
    if (std::rename(tmp_.c_str(), file_.c_str()) != 0) fail(errno);
}

void write_text_atomic(const std::filesystem::path& file, std::string_view text) {
    AtomicFile f(file);
    f.write(text);
    f.commit();
}

}  // namespace rsph::io
