#include "io/limits.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace rsph::io {

namespace {

constexpr double base_bytes = 20.0 * 1024 * 1024;  // the process before any particle: 16-18 MiB measured

// A number from a /sys file ("max" or missing: none).
std::optional<double> read_limit(const std::filesystem::path& f) {
    std::ifstream is(f);
    std::string s;
    if (!(is >> s) || s == "max") return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || !(v > 0.0)) return std::nullopt;
    return v;
}

// `needed` rounded up to three significant digits, so that the value the message suggests suffices.
double round_up(double needed) {
    if (!(needed > 1000.0) || !std::isfinite(needed)) return std::ceil(needed);
    const double unit = std::pow(10.0, std::floor(std::log10(needed)) - 2.0);
    return std::ceil(needed / unit) * unit;
}

std::string limit_hint(const std::string& key, double needed) {
    return " (--set " + key + "=" + number_text(round_up(needed)) + " to allow it)";
}

}  // namespace

double bytes_per_particle(int dimension, double h_factor) {
    switch (dimension) {
        case 1: return 490.0 + 10.0 * h_factor;
        case 2: return 560.0 + 60.0 * h_factor * h_factor;
        default: return 850.0 + 480.0 * h_factor * h_factor * h_factor;
    }
}

double memory_bytes(int dimension, double h_factor, double particles) {
    return base_bytes + bytes_per_particle(dimension, h_factor) * particles;
}

// Measured: 100 B per particle (positions and velocities as 3 doubles, 5 scalars, the ID; the
// jet's Origin adds 4) and 9 KiB of groups and attributes.
double snapshot_bytes(double particles) { return 16384.0 + 104.0 * particles; }
// Measured: 173 B per particle, and the header (the jet's front table grows with the outputs).
double checkpoint_bytes(double particles) { return 65536.0 + 176.0 * particles; }

double snapshot_count(double t_end, double output_interval) {
    if (!(output_interval > 0.0)) return 2.0;
    return 1.0 + std::max(1.0, std::ceil(t_end / output_interval - 1e-9));
}

double checkpoint_count(double t_end, double checkpoint_interval) {
    if (!(checkpoint_interval > 0.0)) return 0.0;
    return std::max(1.0, std::ceil(t_end / checkpoint_interval - 1e-9));
}

double step_count(double t_end, double dt, double snapshots, double checkpoints) {
    return std::max({t_end / dt, snapshots - 1.0, checkpoints, 1.0});
}

double physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    double mem = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
    // A container's memory limit: cgroup v2 (the process's own group, then the root), or v1.
    std::vector<std::filesystem::path> files{"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"};
    std::ifstream cg("/proc/self/cgroup");
    for (std::string line; std::getline(cg, line);)
        if (line.rfind("0::", 0) == 0 && line.size() > 3 && line[3] == '/')
            files.insert(files.begin(), std::filesystem::path("/sys/fs/cgroup") / line.substr(4) / "memory.max");
    for (const auto& f : files)
        if (const auto v = read_limit(f); v && (mem == 0.0 || *v < mem)) mem = *v;
    return mem;
}

std::optional<double> free_disk_bytes(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::path p = std::filesystem::absolute(dir, ec);
    if (ec) return std::nullopt;
    while (!std::filesystem::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
    struct statvfs st{};
    if (::statvfs(p.c_str(), &st) != 0) return std::nullopt;
    return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize);
}

long narrow_count(double n, double max, const char* what) {
    if (!(n >= 0.0 && n <= max))
        throw std::out_of_range(std::string(what) + ": " + count_text(n) + " is not a count in [0, " + number_text(max) + "]");
    return static_cast<long>(n);
}

std::string bytes_text(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 6) bytes /= 1024.0, ++u;
    char buf[64];
    if (!std::isfinite(bytes) || bytes >= 1024.0) std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
    else std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
    return buf;
}

std::string count_text(double n) {
    char buf[64];
    if (std::isfinite(n) && n == std::floor(n) && std::abs(n) < 1e7) std::snprintf(buf, sizeof buf, "%.0f", n);
    else std::snprintf(buf, sizeof buf, "%.3g", n);
    return buf;
}


void check_run_estimate(const Params& p, const RunEstimate& e) {
    const std::string& key = e.count_key;
    if (!std::isfinite(e.particles) || !std::isfinite(e.fluid))
        p.fail(key, e.count_detail + ": more particles than can be counted");
    if (e.fluid < min_fluid_particles)
        p.fail(key, e.count_detail + ": a run needs at least " + count_text(min_fluid_particles) + " fluid particles");
    if (e.particles > max_indexable_particles)
        p.fail(key, e.count_detail + ", more than the " + number_text(max_indexable_particles) +
                        " a run can index (32-bit neighbour lists)");
    const double max_particles = p.real("limits.max_particles");
    if (e.particles > max_particles)
        p.fail(key, e.count_detail + ", more than limits.max_particles = " + number_text(max_particles) +
                        limit_hint("limits.max_particles", e.particles));

    const double need = memory_bytes(e.dimension, e.memory_h_factor(), e.particles);
    const double given = p.real("limits.max_memory");
    const double have = given > 0.0 ? given : physical_memory_bytes();
    if (have > 0.0 && need > have) {
        char each[128];
        std::snprintf(each, sizeof each, "%.0f B each in %dD at h_factor %g, and %s", bytes_per_particle(e.dimension, e.memory_h_factor()),
                      e.dimension, e.h_factor, bytes_text(base_bytes).c_str());
        p.fail(key, count_text(e.particles) + " particles need about " + bytes_text(need) + " of memory (" + each +
                        "), more than " +
                        (given > 0.0 ? "limits.max_memory = " + bytes_text(given)
                                     : "the " + bytes_text(have) + " this machine has") +
                        " (--set limits.max_memory=" + number_text(round_up(need)) + " to try anyway)");
    }

    const double max_snapshots = p.real("limits.max_snapshots");
    if (!(e.snapshots <= max_snapshots))
        p.fail("output.interval", "gives " + count_text(e.snapshots) +
                                      " snapshots (t_end / output.interval, and the initial one), more than "
                                      "limits.max_snapshots = " +
                                      number_text(max_snapshots) + limit_hint("limits.max_snapshots", e.snapshots));
    const double max_checkpoints = p.real("limits.max_checkpoints");
    if (!(e.checkpoints <= max_checkpoints))
        p.fail("checkpoint.interval", "gives " + count_text(e.checkpoints) +
                                          " checkpoints (t_end / checkpoint.interval), more than limits.max_checkpoints = " +
                                          number_text(max_checkpoints) + limit_hint("limits.max_checkpoints", e.checkpoints));
    const double max_steps = p.real("limits.max_steps");
    if (!(e.steps <= max_steps)) {
        char dt[64];
        std::snprintf(dt, sizeof dt, "%.3g", e.dt);
        // the key that sets the count: the run's length, or the interval that forces short steps
        const bool by_dt = !(e.steps > e.t_end_steps());
        const std::string why = by_dt ? std::string("t_end / dt, dt = cfl h / vsig = ") + dt + " from the initial states"
                                      : "one step at least per output and checkpoint time";
        p.fail(by_dt ? "t_end" : e.checkpoints >= e.snapshots - 1.0 ? "checkpoint.interval" : "output.interval",
               "needs about " + count_text(e.steps) + " time steps (" + why + "), more than limits.max_steps = " +
                   number_text(max_steps) + limit_hint("limits.max_steps", e.steps));
    }
}

void check_disk(const Params& p, const RunEstimate& e, const std::filesystem::path& out, double snapshots_done) {
    const double snapshots = std::max(0.0, e.snapshots - snapshots_done);
    const double need = snapshots * snapshot_bytes(e.snapshot_particles) +
                        (e.checkpoints > 0.0 ? 3.0 * checkpoint_bytes(e.particles) : 0.0) + 1024.0 * 1024.0;
    const auto have = free_disk_bytes(out);
    if (!have || need <= *have) return;
    std::string what = count_text(snapshots) + " snapshots of about " + bytes_text(snapshot_bytes(e.snapshot_particles));
    if (e.checkpoints > 0.0) what += " and checkpoints of " + bytes_text(checkpoint_bytes(e.particles));
    p.fail("output.interval", what + " need about " + bytes_text(need) + ", more than the " + bytes_text(*have) +
                                  " free at " + out.string() + " (raise output.interval, or free space there)");
}

}  // namespace rsph::io
