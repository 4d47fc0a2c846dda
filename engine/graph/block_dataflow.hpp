#pragma once
// A two-stage dataflow over blocks of consecutive particles: first(k) for every block, and
// second(k) as soon as first(j) has finished for every block j in deps[k], instead of after a
// barrier behind all first() calls. first(k) may fill deps[k] itself (it is read when first(k)
// returns) and may report that block k is not ready (false): second() of k and of every block
// depending on k is then left to the caller, who gets those blocks back, ascending.
//
// Which thread runs which block, and when, varies; what each call computes must not (the stages
// write per-particle results only), so results stay bitwise the same for any thread count.
#include <cstdint>
#include <mutex>
#include <vector>

#include <tbb/task_group.h>

namespace rsph {

template <class First, class Second>
std::vector<std::uint32_t> run_block_dataflow(std::size_t blocks, std::vector<std::vector<std::uint32_t>>& deps,
                                               First&& first, Second&& second) {
    std::vector<std::uint8_t> done(blocks, 0), ok(blocks, 0), deferred(blocks, 0);
    std::vector<std::uint32_t> pending(blocks, 0);
    std::vector<std::vector<std::uint32_t>> waiters(blocks);
    std::mutex m;
    tbb::task_group tg;
    for (std::size_t k = 0; k < blocks; ++k) {
        tg.run([&, k] {
            const bool good = first(k);
            std::vector<std::uint32_t> ready;
            {
                std::lock_guard<std::mutex> lock(m);
                done[k] = 1;
                ok[k] = good ? 1 : 0;
                if (!good) deferred[k] = 1;
                for (const std::uint32_t j : deps[k]) {
                    if (j == k) continue;
                    if (!done[j]) {
                        waiters[j].push_back(static_cast<std::uint32_t>(k));
                        ++pending[k];
                    } else if (!ok[j]) {
                        deferred[k] = 1;
                    }
                }
                for (const std::uint32_t w : waiters[k]) {
                    if (!good) deferred[w] = 1;
                    if (--pending[w] == 0 && !deferred[w]) ready.push_back(w);
                }
                if (pending[k] == 0 && !deferred[k]) ready.push_back(static_cast<std::uint32_t>(k));
            }
            for (const std::uint32_t r : ready) tg.run([&second, r] { second(r); });
        });
    }
    tg.wait();
    std::vector<std::uint32_t> left;
    for (std::size_t k = 0; k < blocks; ++k)
        if (deferred[k]) left.push_back(static_cast<std::uint32_t>(k));
    return left;
}

}  // namespace rsph
