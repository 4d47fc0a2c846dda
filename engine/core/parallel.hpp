#pragma once
// The stages' view of parallelism: loops over independent items and exact reductions. Besides this
// file and graph/, stages use oneTBB only for thread-local scratch and counters. Every loop writes
// per-item results, and the only reductions are min/max and integer sums (exact), so results do
// not depend on the thread count.
#include <algorithm>
#include <cstddef>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace rsph {

inline constexpr std::size_t parallel_grain = 256;

template <class F>
void parallel_for(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, parallel_grain),
                      [&f](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
                      });
}

// Loop over chunks, for bodies that keep per-chunk scratch space.
template <class F>
void parallel_for_chunks(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, parallel_grain),
                      [&f](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
}

template <class F>
double parallel_min(std::size_t n, F&& f) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, parallel_grain),
        std::numeric_limits<double>::infinity(),
        [&f](const tbb::blocked_range<std::size_t>& r, double m) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) m = std::min(m, f(i));
            return m;
        },
        [](double a, double b) { return std::min(a, b); });
}

template <class F>
double parallel_max(std::size_t n, F&& f) {
    return -parallel_min(n, [&f](std::size_t i) { return -f(i); });
}

// Sum of integer counts (exact, so independent of the split).
template <class F>
std::size_t parallel_count(std::size_t n, F&& f) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, parallel_grain), std::size_t{0},
        [&f](const tbb::blocked_range<std::size_t>& r, std::size_t s) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) s += f(i);
            return s;
        },
        [](std::size_t a, std::size_t b) { return a + b; });
}

// Loop over fixed blocks [k * block, (k + 1) * block) with one scratch object per thread, for
// bodies whose result must not depend on how the range is split (the blocks are fixed).
template <class Scratch, class F>
void parallel_for_blocks(std::size_t n, std::size_t block, F&& f) {
    tbb::enumerable_thread_specific<Scratch> scratch;
    const std::size_t blocks = (n + block - 1) / block;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        Scratch& s = scratch.local();
        for (std::size_t k = r.begin(); k != r.end(); ++k) f(k * block, std::min(n, (k + 1) * block), s);
    });
}

// Any item for which pred(i) holds: the lowest such index, or n if none (deterministic).
template <class F>
std::size_t parallel_find_first(std::size_t n, F&& pred) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n, parallel_grain), n,
        [&pred](const tbb::blocked_range<std::size_t>& r, std::size_t best) {
            for (std::size_t i = r.begin(); i != r.end() && i < best; ++i)
                if (pred(i)) return std::min(best, i);
            return best;
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
}

}  // namespace rsph
