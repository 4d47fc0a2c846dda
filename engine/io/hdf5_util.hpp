#pragma once
// HDF5 through its C API, for the readers and writers of io/: identifiers owned by Handle, every
// failure an H5Failure with the system's or HDF5's reason, attribute and dataset reads that
// check the shape they expect. Internal to io/ (snapshot.cpp, initial_conditions.cpp).
#include <hdf5.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"

namespace rsph::io::h5 {

// Internal failure; the public functions prefix it with the file name. `err` is the errno of the
// system call that failed under HDF5, 0 where none did.
struct H5Failure : std::runtime_error {
    H5Failure(const std::string& what, int e = 0) : std::runtime_error(what), err(e) {}
    int err;
};

inline std::string describe(std::string_view what, std::string_view name) {
    std::string msg(what);
    if (!name.empty()) msg.append(" '").append(name).append("'");
    return msg;
}

[[noreturn]] inline void fail(std::string_view what, std::string_view name = {}) {
    throw H5Failure(describe(what, name));
}

struct Hdf5Reason {
    std::string text;  // the innermost (most specific) message, its first line
    int err = 0;       // the errno it reports, if any
};

// HDF5's account of the last failed call. Its file drivers put the errno of a failed system call
// into the message ("file write failed: time = <ctime, with its newline>, filename = ..., errno
// = 28, error message = 'No space left on device', ..."): that errno is the reason worth stating.
inline Hdf5Reason hdf5_reason() {
    Hdf5Reason reason;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
            auto& r = *static_cast<Hdf5Reason*>(out);
            if (!e->desc) return 0;
            const std::string_view desc = e->desc;
            if (r.text.empty()) r.text = desc.substr(0, desc.find('\n'));
            if (const auto at = desc.find("errno = "); r.err == 0 && at != std::string_view::npos)
                r.err = std::atoi(e->desc + at + 8);
            return 0;
        },
        &reason);
    H5Eclear2(H5E_DEFAULT);
    return reason;
}

// For a failed HDF5 call: `what` plus the system's reason where a system call failed, else HDF5's.
[[noreturn]] inline void fail_h5(std::string_view what, std::string_view name = {}) {
    std::string msg = describe(what, name);
    const Hdf5Reason reason = hdf5_reason();
    if (reason.err != 0)
        msg.append(": ").append(system_reason(reason.err));
    else if (!reason.text.empty())
        msg.append(": ").append(reason.text);
    throw H5Failure(msg, reason.err);
}

// Failures become exceptions, so HDF5's own stderr dump is only noise. Every entry point of io/
// calls this first. After a write that failed (a full disk), HDF5 1.10 keeps the file
// half-closed and crashes closing it again when the process exits (H5F__close_cb under
// H5_term_library, SIGSEGV). Every file here is closed explicitly, so the library's exit-time
// clean-up is not needed: it is turned off, before the library's first call initialises it.
inline void silence_hdf5_errors() {
    [[maybe_unused]] static const bool exit_cleanup_off = H5dont_atexit() >= 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// Owns one HDF5 identifier; `close` is explicit where its failure matters (a file, a dataset).
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer closer, std::string_view what, std::string_view name = {})
        : id_(id), closer_(closer) {
        if (id_ < 0) fail_h5(what, name);
    }
    Handle(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id_ >= 0) closer_(id_);
    }
    hid_t get() const { return id_; }
    void close(std::string_view what, std::string_view name = {}) {
        const herr_t status = closer_(std::exchange(id_, H5I_INVALID_HID));
        if (status < 0) fail_h5(what, name);
    }

private:
    hid_t id_;
    Closer closer_;
};

inline void check(herr_t status, std::string_view what, std::string_view name = {}) {
    if (status < 0) fail_h5(what, name);
}

inline bool has_link(hid_t loc, const char* name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

inline Handle open_group(hid_t parent, const char* name) {
    return {H5Gopen2(parent, name, H5P_DEFAULT), H5Gclose, "missing group", name};
}

// Reads an attribute of exactly n elements (scalar counts as 1), converting to mem_type.
inline void read_attr(hid_t loc, const char* name, hid_t mem_type, void* out, hssize_t n = 1) {
    Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, "missing attribute", name);
    Handle space(H5Aget_space(attr.get()), H5Sclose, "cannot read attribute space", name);
    if (H5Sget_simple_extent_npoints(space.get()) != n) fail("unexpected size of attribute", name);
    check(H5Aread(attr.get(), mem_type, out), "cannot read attribute", name);
}

template <class T>
T read_attr(hid_t loc, const char* name, hid_t mem_type) {
    T value{};
    read_attr(loc, name, mem_type, &value);
    return value;
}

inline std::string read_string_attr(hid_t loc, const char* name) {
    Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose, "missing attribute", name);
    Handle type(H5Aget_type(attr.get()), H5Tclose, "cannot read attribute type", name);
    if (H5Tget_class(type.get()) != H5T_STRING) fail("attribute is not a string", name);
    if (H5Tis_variable_str(type.get()) > 0) {
        char* buf = nullptr;
        check(H5Aread(attr.get(), type.get(), &buf), "cannot read attribute", name);
        std::string s = buf ? buf : "";
        H5free_memory(buf);
        return s;
    }
    std::string s(H5Tget_size(type.get()), '\0');
    check(H5Aread(attr.get(), type.get(), s.data()), "cannot read attribute", name);
    s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
    return s;
}

// Reads a dataset whose shape must be rows x cols (cols == 1: 1-D).
template <class T>
std::vector<T> read_dataset(hid_t group, const char* name, hid_t mem_type, hsize_t rows,
                            hsize_t cols = 1) {
    Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, "missing dataset", name);
    Handle space(H5Dget_space(set.get()), H5Sclose, "cannot read dataspace", name);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    if (rank != (cols == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
        dims[0] != rows || (cols != 1 && dims[1] != cols))
        fail("unexpected shape of dataset", name);
    std::vector<T> out(rows * cols);
    if (!out.empty())
        check(H5Dread(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
              "cannot read dataset", name);
    return out;
}

inline hsize_t dataset_rows(hid_t group, const char* name) {
    Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, "missing dataset", name);
    Handle space(H5Dget_space(set.get()), H5Sclose, "cannot read dataspace", name);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 1 ||
        H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
        fail("unexpected shape of dataset", name);
    return dims[0];
}

}  // namespace rsph::io::h5
