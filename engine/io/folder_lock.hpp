#pragma once
// One run at a time per output folder: DIR/.rsph.lock, locked with flock(2) for the run's life and
// naming its holder (PID and host). The kernel drops the lock when its holder exits or dies, so
// the file a finished or killed run leaves behind blocks nobody; the next run takes it over.
#include <filesystem>

#include "io/params.hpp"

namespace rsph::io {

// Another process holds the folder: the run is refused before it touches anything (exit 2, like
// other input that cannot run).
class FolderBusy : public ParamError {
public:
    using ParamError::ParamError;
};

class FolderLock {
public:
    static constexpr const char* file_name = ".rsph.lock";

    FolderLock() = default;  // holds nothing
    // Locks the existing folder `dir`. Throws FolderBusy naming the folder and the holder when
    // another process holds it, WriteError when the lock file cannot be created. Where the file
    // system offers no locks (some network mounts), says so on stderr and holds nothing.
    explicit FolderLock(const std::filesystem::path& dir);
    FolderLock(FolderLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    FolderLock& operator=(FolderLock&& o) noexcept;
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;
    ~FolderLock() { release(); }

    bool held() const { return fd_ >= 0; }
    void release();

private:
    int fd_ = -1;
};

}  // namespace rsph::io
