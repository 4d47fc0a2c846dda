#include "io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <utility>

#include "io/atomic_file.hpp"

namespace rsph::io {
namespace {

// "PID HOST" as the holder wrote it. The holder writes it right after taking the lock, so an
// empty file is read again for a moment before giving up on naming it.
std::string holder_of(int fd) {
    for (int attempt = 0; attempt < 20; ++attempt) {
        char buf[256];
        const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
        if (n > 0) {
            std::string s(buf, static_cast<std::size_t>(n));
            while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
            const auto space = s.find(' ');
            if (space != std::string::npos) return "pid " + s.substr(0, space) + " on host " + s.substr(space + 1);
            if (!s.empty()) return "pid " + s;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return "a process that did not name itself";
}

std::string host_name() {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
    return buf;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / file_name;
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw WriteError(file, system_reason(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        if (err == EWOULDBLOCK) {
            const std::string holder = holder_of(fd);
            ::close(fd);
            throw FolderBusy(dir.string() + ": another run is writing into this folder (" + holder + ", lock file " +
                             file.string() + "); wait for it to end or choose another --out");
        }
        ::close(fd);
        // ENOLCK, EOPNOTSUPP, ...: a file system without locks must not stop the run
        std::cerr << "rsph: note: " << dir.string() << ": the folder cannot be locked (" << system_reason(err)
                  << "): a second run into it would not be refused\n";
        return;
    }
    fd_ = fd;
    // Who holds it, for the message of a refused run. Not being able to say so (a full disk) does
    // not weaken the lock: the run goes on, and its first output meets the same cause.
    const std::string text = std::to_string(::getpid()) + " " + host_name() + "\n";
    [[maybe_unused]] const bool named =
        ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
}

FolderLock& FolderLock::operator=(FolderLock&& o) noexcept {
    if (this != &o) {
        release();
        fd_ = std::exchange(o.fd_, -1);
    }
    return *this;
}

void FolderLock::release() {
    // closing the last descriptor of the open file releases the flock; the file stays
    if (fd_ >= 0) ::close(std::exchange(fd_, -1));
}

}  // namespace rsph::io
