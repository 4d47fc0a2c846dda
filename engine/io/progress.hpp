#pragma once
// Progress of a long run: on a terminal one line rewritten in place (simulated time, step, dt,
// particles, particle-updates per second, ETA); otherwise one plain line every `every` steps.
#include <chrono>
#include <cstdint>
#include <cstdio>

#include <unistd.h>

namespace rsph {

class Progress {
public:
    enum class Mode { off, auto_detect };

    explicit Progress(Mode mode = Mode::auto_detect, std::uint64_t every = 100)
        : enabled_(mode != Mode::off), tty_(isatty(fileno(stderr)) != 0), every_(every) {}

    void start(double t0, double t_end) {
        t0_ = t0;
        t_end_ = t_end;
        wall0_ = clock::now();
        last_print_ = wall0_;
        updates_ = 0;
    }

    void update(double t, std::uint64_t step, double dt, std::size_t n) {
        updates_ += n;
        if (!enabled_) return;
        const auto now = clock::now();
        if (tty_) {
            if (std::chrono::duration<double>(now - last_print_).count() < 0.2) return;
            last_print_ = now;
            print(t, step, dt, n, "\r", "");
        } else if (every_ && step % every_ == 0) {
            print(t, step, dt, n, "", "\n");
        }
    }

    void finish(double t, std::uint64_t step, std::size_t n) {
        if (!enabled_) return;
        print(t, step, 0.0, n, tty_ ? "\r" : "", "\n");
    }

    double wall_seconds() const { return std::chrono::duration<double>(clock::now() - wall0_).count(); }
    double updates_per_second() const {
        const double w = wall_seconds();
        return w > 0.0 ? static_cast<double>(updates_) / w : 0.0;
    }

private:
    using clock = std::chrono::steady_clock;

    void print(double t, std::uint64_t step, double dt, std::size_t n, const char* pre, const char* post) const {
        const double wall = wall_seconds();
        const double frac = t_end_ > t0_ ? (t - t0_) / (t_end_ - t0_) : 1.0;
        const double eta = frac > 0.0 ? wall * (1.0 - frac) / frac : 0.0;
        std::fprintf(stderr, "%st = %.6g / %.6g  step %llu  dt = %.3e  N = %zu  %.3g updates/s  ETA %.1f s   %s", pre, t,
                     t_end_, static_cast<unsigned long long>(step), dt, n, updates_per_second(), eta, post);
        std::fflush(stderr);
    }

    bool enabled_;
    bool tty_;
    std::uint64_t every_;
    double t0_ = 0.0, t_end_ = 0.0;
    clock::time_point wall0_, last_print_;
    std::uint64_t updates_ = 0;
};

}  // namespace rsph
