#pragma once
#include <string>

namespace rsph::app {

struct BenchOptions {
    int dim = 3;
    long n = 100000;  // total particles (rounded to a whole lattice)
    std::string scheme = "rsph";  // sph | gsph | gsph2 | rsph
    std::string kernel = "gaussian";  // the `kernel` key's values (kernels/kernel_table.hpp)
    int steps = 10;
    int threads = 0;
    bool density_jump = false;
    long pair_block = 0;           // particles per pair block (0: pair_block_size); results do not depend on it
    std::string snapshot;          // where to write the final state (an rsph snapshot); empty: nowhere
};

// The whole step on a generated periodic box; prints one JSON line. Returns the exit code.
int bench_command(const BenchOptions& opt);

}  // namespace rsph::app
