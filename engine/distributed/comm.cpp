#include "distributed/comm.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <mpi.h>  // its C interface only (engine/CMakeLists.txt)

namespace rsph {

namespace {

bool started_by_mpirun() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

bool& we_initialised() {
    static bool v = false;
    return v;
}

void check(int rc, const char* what) {
    if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// MPI counts are int: a buffer over 2 GiB is refused with a message (not split).
std::vector<int> int_counts(const std::vector<std::size_t>& n, const char* what) {
    std::vector<int> c(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
        if (n[i] > static_cast<std::size_t>(std::numeric_limits<int>::max()))
            throw std::runtime_error(std::string("MPI: ") + what + ": a buffer over 2 GiB");
        c[i] = static_cast<int>(n[i]);
    }
    return c;
}

std::vector<int> displacements(const std::vector<int>& counts, const char* what) {
    std::vector<int> d(counts.size(), 0);
    long long total = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        if (total > std::numeric_limits<int>::max()) throw std::runtime_error(std::string("MPI: ") + what + ": over 2 GiB in all");
        d[i] = static_cast<int>(total);
        total += counts[i];
    }
    if (total > std::numeric_limits<int>::max()) throw std::runtime_error(std::string("MPI: ") + what + ": over 2 GiB in all");
    return d;
}

}  // namespace

Comm& Comm::world() {
    static Comm c;
    return c;
}

void Comm::init(int* argc, char*** argv) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised || !started_by_mpirun()) return;
    // The step's stages run in oneTBB tasks, one MPI call at a time but not always on the main
    // thread (graph/step_graph.hpp): serialized.
    int provided = 0;
    check(MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_SERIALIZED) throw std::runtime_error("MPI: the library does not support MPI_THREAD_SERIALIZED");
    we_initialised() = true;
    Comm& w = world();
    MPI_Comm_rank(MPI_COMM_WORLD, &w.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &w.size_);
}

void Comm::finalize() {
    if (!we_initialised()) return;
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
}

void Comm::abort(int code) {
    if (we_initialised()) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}

double Comm::min(double v) const {
    if (!distributed()) return v;
    double r = v;
    check(MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    return r;
}

double Comm::max(double v) const {
    if (!distributed()) return v;
    double r = v;
    check(MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
    return r;
}

void Comm::min(std::vector<double>& v) const {
    if (!distributed() || v.empty()) return;
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
}

std::uint64_t Comm::sum(std::uint64_t v) const {
    if (!distributed()) return v;
    std::uint64_t r = 0;
    check(MPI_Allreduce(&v, &r, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
    return r;
}

void Comm::sum(std::vector<std::uint64_t>& v) const {
    if (!distributed() || v.empty()) return;
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD),
          "MPI_Allreduce");
}

bool Comm::any(bool v) const {
    if (!distributed()) return v;
    int in = v ? 1 : 0, out = 0;
    check(MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "MPI_Allreduce");
    return out != 0;
}

std::uint64_t Comm::exclusive_sum(std::uint64_t v) const {
    if (!distributed()) return 0;
    std::uint64_t r = 0;
    check(MPI_Exscan(&v, &r, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD), "MPI_Exscan");
    return rank_ == 0 ? 0 : r;
}

double Comm::ordered_sum(const std::vector<double>& v) const {
    double s = 0.0;
    if (distributed() && rank_ > 0) check(MPI_Recv(&s, 1, MPI_DOUBLE, rank_ - 1, 71, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    for (double x : v) s += x;
    if (!distributed()) return s;
    if (rank_ + 1 < size_) check(MPI_Send(&s, 1, MPI_DOUBLE, rank_ + 1, 71, MPI_COMM_WORLD), "MPI_Send");
    check(MPI_Bcast(&s, 1, MPI_DOUBLE, size_ - 1, MPI_COMM_WORLD), "MPI_Bcast");
    return s;
}

void Comm::exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& out) const {
    if (!distributed()) {
        out.resize(1);
        out[0] = send.at(0);
        return;
    }
    const auto n = static_cast<std::size_t>(size_);
    std::vector<std::size_t> sn(n);
    for (std::size_t r = 0; r < n; ++r) sn[r] = send[r].size();
    const std::vector<int> scount = int_counts(sn, "exchange");
    std::vector<int> rcount(n);
    check(MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Alltoall");
    // Straight from and into the per-rank buffers: no staging copies.
    out.resize(n);
    std::vector<MPI_Request> req;
    req.reserve(2 * n);
    for (std::size_t r = 0; r < n; ++r) {
        if (r == static_cast<std::size_t>(rank_)) {
            out[r] = send[r];
            continue;
        }
        out[r].resize(static_cast<std::size_t>(rcount[r]));
        if (rcount[r] > 0) {
            req.emplace_back();
            check(MPI_Irecv(out[r].data(), rcount[r], MPI_CHAR, static_cast<int>(r), 72, MPI_COMM_WORLD, &req.back()), "MPI_Irecv");
        }
    }
    for (std::size_t r = 0; r < n; ++r) {
        if (r == static_cast<std::size_t>(rank_) || scount[r] == 0) continue;
        req.emplace_back();
        check(MPI_Isend(send[r].data(), scount[r], MPI_CHAR, static_cast<int>(r), 72, MPI_COMM_WORLD, &req.back()), "MPI_Isend");
    }
    check(MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
}

std::vector<std::vector<char>> Comm::all_gather(const std::vector<char>& mine) const {
    if (!distributed()) return {mine};
    const auto n = static_cast<std::size_t>(size_);
    int count = int_counts({mine.size()}, "all_gather")[0];
    std::vector<int> counts(n);
    check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
    const std::vector<int> disp = displacements(counts, "all_gather");
    std::vector<char> buf(static_cast<std::size_t>(disp.back()) + static_cast<std::size_t>(counts.back()));
    check(MPI_Allgatherv(mine.data(), count, MPI_CHAR, buf.data(), counts.data(), disp.data(), MPI_CHAR, MPI_COMM_WORLD),
          "MPI_Allgatherv");
    std::vector<std::vector<char>> out(n);
    for (std::size_t r = 0; r < n; ++r) out[r].assign(buf.begin() + disp[r], buf.begin() + disp[r] + counts[r]);
    return out;
}

void Comm::gather(const std::vector<char>& mine, std::vector<std::vector<char>>& out) const {
    if (!distributed()) {
        out.resize(1);
        out[0] = mine;
        return;
    }
    const auto n = static_cast<std::size_t>(size_);
    int count = int_counts({mine.size()}, "gather")[0];
    std::vector<int> counts(n);
    check(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    std::vector<int> disp(n, 0);
    if (root()) {
        disp = displacements(counts, "gather");
        staging_.resize(static_cast<std::size_t>(disp.back()) + static_cast<std::size_t>(counts.back()));
    }
    check(MPI_Gatherv(mine.data(), count, MPI_CHAR, staging_.data(), counts.data(), disp.data(), MPI_CHAR, 0, MPI_COMM_WORLD),
          "MPI_Gatherv");
    if (!root()) {
        out.clear();
        return;
    }
    out.resize(n);
    for (std::size_t r = 0; r < n; ++r) out[r].assign(staging_.begin() + disp[r], staging_.begin() + disp[r] + counts[r]);
}

std::string Comm::broadcast(const std::string& s, int from) const {
    if (!distributed()) return s;
    std::uint64_t len = s.size();
    check(MPI_Bcast(&len, 1, MPI_UINT64_T, from, MPI_COMM_WORLD), "MPI_Bcast");
    std::string out = rank_ == from ? s : std::string(len, '\0');
    check(MPI_Bcast(out.data(), static_cast<int>(len), MPI_CHAR, from, MPI_COMM_WORLD), "MPI_Bcast");
    return out;
}

}  // namespace rsph
