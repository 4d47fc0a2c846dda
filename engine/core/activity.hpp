#pragma once
// What the process is doing, for the one line that an out-of-memory failure prints (app/main.cpp):
// the command sets what it is about to do ("setting up the case (N particles)"), each stage of a
// step names itself (StepContext::timed), and operator new records the size of a request that
// failed. Relaxed atomics: one writer at a time, read once after the failure has unwound.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

namespace rsph::activity {

namespace detail {
inline std::string setup;  // set by the command before any stage runs
inline std::atomic<const char*> stage{nullptr};
inline std::atomic<bool> in_stage{false};
inline std::atomic<std::uint64_t> step{0};
inline std::atomic<std::size_t> particles{0};
inline std::atomic<std::size_t> failed_request{0};
}  // namespace detail

// Before a stage of the run: nothing of the stage is set up yet.
inline void set(std::string what) {
    detail::setup = std::move(what);
    detail::stage.store(nullptr, std::memory_order_relaxed);
    detail::in_stage.store(false, std::memory_order_relaxed);
}

// Around the body of a stage; an exception that leaves the stage skips leave_stage(), so the
// stage stays named.
inline void enter_stage(const char* name, std::uint64_t steps_taken, std::size_t particles) {
    detail::stage.store(name, std::memory_order_relaxed);
    detail::step.store(steps_taken, std::memory_order_relaxed);
    detail::particles.store(particles, std::memory_order_relaxed);
    detail::in_stage.store(true, std::memory_order_relaxed);
}
inline void leave_stage() { detail::in_stage.store(false, std::memory_order_relaxed); }

inline void note_failed_request(std::size_t bytes) { detail::failed_request.store(bytes, std::memory_order_relaxed); }
inline std::size_t failed_request() { return detail::failed_request.load(std::memory_order_relaxed); }

// What follows "out of memory": "while setting up the case (N particles)" (what the command set),
// "in the density stage of step 13 (N particles)" or "at step 13, after its boundaries stage (...)"
// (outputs, checkpoints and the run's own bookkeeping come between the stages).
inline std::string describe() {
    const char* stage = detail::stage.load(std::memory_order_relaxed);
    if (!stage) return "while " + (detail::setup.empty() ? std::string("starting") : detail::setup);
    const std::string step = std::to_string(detail::step.load(std::memory_order_relaxed) + 1);
    const std::string n = " (" + std::to_string(detail::particles.load(std::memory_order_relaxed)) + " particles)";
    if (detail::in_stage.load(std::memory_order_relaxed)) return std::string("in the ") + stage + " stage of step " + step + n;
    return "at step " + step + ", after its " + stage + " stage" + n;
}

}  // namespace rsph::activity
