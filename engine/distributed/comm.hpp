#pragma once
// The ranks of a distributed run (MPI), seen through the few operations the engine needs: exact
// reductions (MIN/MAX, integer sums, OR), a sum in the serial order, personalised all-to-all
// exchanges of byte buffers and a gather to rank 0. MPI is initialised only when the process was
// started by mpirun (its environment says so); a plain `rsph run` never touches MPI and is one
// rank. This file's .cpp is the only user of MPI besides parallel HDF5 (snapshot_share.cpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rsph {

class Comm {
public:
    // The process's ranks; init() must have run (main) for more than one.
    static Comm& world();
    // Start MPI if mpirun launched this process (OMPI_COMM_WORLD_SIZE or PMI_SIZE set); idempotent.
    static void init(int* argc, char*** argv);
    static void finalize();
    // Stop every rank (an error on one rank that the others cannot learn of).
    [[noreturn]] static void abort(int code);

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool distributed() const { return size_ > 1; }
    bool root() const { return rank_ == 0; }

    double min(double v) const;
    double max(double v) const;
    void min(std::vector<double>& v) const;  // element-wise, in place
    std::uint64_t sum(std::uint64_t v) const;
    void sum(std::vector<std::uint64_t>& v) const;
    bool any(bool v) const;
    // The sum of the values of exclusive lower ranks (0 on rank 0).
    std::uint64_t exclusive_sum(std::uint64_t v) const;
    // Sum of every rank's values in rank order, each rank's in its own order: bitwise the sum one
    // process gives over their concatenation (a chain: rank r adds its values to what r-1 passed).
    double ordered_sum(const std::vector<double>& v) const;
    // send[r] goes to rank r; recv[r] gets what rank r sent here. The buffers keep their
    // capacity from call to call (a step's exchanges are alike), so pass the same ones again.
    void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) const;
    // Every rank's buffer, by rank, on every rank.
    std::vector<std::vector<char>> all_gather(const std::vector<char>& mine) const;
    // Every rank's buffer, by rank, into out on rank 0 (out is left empty elsewhere).
    void gather(const std::vector<char>& mine, std::vector<std::vector<char>>& out) const;
    std::string broadcast(const std::string& s, int from) const;

private:
    int rank_ = 0;
    int size_ = 1;
    mutable std::vector<char> staging_;  // gather's receive buffer, kept between calls
};

}  // namespace rsph
