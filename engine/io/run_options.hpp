#pragma once
// What every case run takes from the command line, whatever the case.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "io/progress.hpp"

namespace rsph {

struct RunOptions {
    std::optional<std::filesystem::path> out;  // none: no files (convergence levels, tests)
    Progress::Mode progress = Progress::Mode::off;
    std::uint64_t progress_every = 100;  // steps between plain progress lines when not on a terminal
    int threads = 0;                     // only recorded; the caller sets the TBB limit
    std::optional<std::filesystem::path> restart;  // continue from this folder's checkpoint.bin
    bool reuse_neighbours = true;  // false: neighbour lists queried afresh every step (tests: same results)
};

}  // namespace rsph
