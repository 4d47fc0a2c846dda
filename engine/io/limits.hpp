#pragma once
// What a run will ask of the machine, estimated from its keys before anything is allocated:
// particles, memory, time steps, snapshots and their bytes on disk. A case computes a RunEstimate
// from its keys; check_run_estimate and check_disk refuse it with one ParamError naming the key
// when it exceeds a limits.* key or what the machine has (physical memory, free disk).
//
// Memory is base + bytes_per_particle(d, h_factor) x particles, measured as the peak resident set
// (/usr/bin/time -v) of the two cases at 2.5e4-1.7e5 particles, the fixed part subtracted:
//   1D shock tube: 456-500 B per particle for h_factor 0.6-2.7 (hardly any dependence: 5-16 neighbours);
//   3D free jet: 859, 1028, 1767, 2544, 4384, 12555 B at h_factor 0.6, 0.9, 1.2, 1.5, 2, 3;
//   2D: only the bench box, 469 B at h_factor 0.9 (the 1D and 3D cases run 1.2-1.3x their bench box).
// The fits are within -5 % / +17 % of every measured point (docs/performance.md's 768-923 B are the
// 3D bench box, which has no ghost layers).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "io/params.hpp"

namespace rsph::io {

struct RunEstimate {
    std::string count_key;       // the key the particle count follows from ("mass", "spacing")
    std::string count_detail;    // how, for the message ("166 fluid + 12 boundary particles")
    int dimension = 1;
    double h_factor = 0.9;
    double support_factor = 3.0;  // of the kernel, in units of h
    double fluid = 0.0;          // fluid particles at the start
    double particles = 0.0;      // most particles at once, every kind
    double snapshot_particles = 0.0;  // particles per snapshot (the most)
    double dt = 0.0;             // the first time step, cfl h / vsig from the initial states
    double steps = 0.0;          // at least: t_end / dt, and one per output and checkpoint
    double snapshots = 0.0;      // initial, one per output.interval, final
    double checkpoints = 0.0;
    double t_end = 0.0;

    double t_end_steps() const { return t_end / dt; }
    // The memory model's h_factor: that of the Gaussian (support 3h, with which it was measured)
    // reaching as many neighbours as this kernel does at h_factor.
    double memory_h_factor() const { return h_factor * support_factor / 3.0; }
};

// The fewest fluid particles a case may have.
inline constexpr double min_fluid_particles = 8;
// The most a run can index: the neighbour lists hold 32-bit particle indices.
inline constexpr double max_indexable_particles = 4294967295.0;

double bytes_per_particle(int dimension, double h_factor);
double memory_bytes(int dimension, double h_factor, double particles);  // the whole process
double snapshot_bytes(double particles);    // one HDF5 snapshot
double checkpoint_bytes(double particles);  // one checkpoint.bin
// Snapshots and checkpoints as run_loop writes them over [0, t_end].
double snapshot_count(double t_end, double output_interval);
double checkpoint_count(double t_end, double checkpoint_interval);
// t_end / dt and one step per output and checkpoint time.
double step_count(double t_end, double dt, double snapshots, double checkpoints);

// Physical memory: sysconf's, or the cgroup's limit where that is lower.
double physical_memory_bytes();
// Free bytes for an unprivileged writer on the file system of `dir` (its nearest existing ancestor).
std::optional<double> free_disk_bytes(const std::filesystem::path& dir);

// Refuses (ParamError naming the key) too few or too many particles, more memory than
// limits.max_memory (0: physical memory), more steps, snapshots or checkpoints than their limits.
void check_run_estimate(const Params& p, const RunEstimate& e);
// Refuses snapshots and checkpoints (the newest two and one being written) that need more than
// the free disk at `out`; `snapshots_done` are already there (a continued run).
void check_disk(const Params& p, const RunEstimate& e, const std::filesystem::path& out, double snapshots_done = 0.0);

// A count computed from keys, as an integer: refused (std::out_of_range naming `what`) unless it
// is finite and in [0, max]. For the set-up functions, which tests and tools call without the
// case's checks; the cases refuse such keys first, with a ParamError.
long narrow_count(double n, double max, const char* what);

// "23.4 GiB", "512 B"; an estimate in three significant digits ("4.3e+12", whole below 10^7).
// (Limits and bounds are printed exactly, by number_text.)
std::string bytes_text(double bytes);
std::string count_text(double n);

}  // namespace rsph::io
