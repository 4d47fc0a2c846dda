// The decomposition's parts on several ranks (ctest runs this under mpirun -n 3): the distributed
// sort is the serial spatial sort, the halo holds every partner (brute force over all particles),
// boundary rules run on the gathered particles give the serial IDs and order, and a snapshot the
// ranks write together is the one a single process writes.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <random>

#include "core/spatial_sort.hpp"
#include "distributed/comm.hpp"
#include "distributed/domain.hpp"
#include "distributed/snapshot_share.hpp"
#include "io/atomic_file.hpp"
#include "io/snapshot.hpp"
#include "kernels/gaussian.hpp"

using namespace rsph;

namespace {

// The same particles on every rank: a jittered lattice in a periodic box, h varying by 3x.
Particles<3> cloud(std::size_t side) {
    Particles<3> p;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 0.3), hu(0.6, 1.8);
    std::uint64_t id = 1000;
    for (std::size_t i = 0; i < side; ++i)
        for (std::size_t j = 0; j < side; ++j)
            for (std::size_t k = 0; k < side; ++k) {
                Vec<3> x(i + 0.5 + u(rng), j + 0.5 + u(rng), k + 0.5 + u(rng));
                p.append(x, Vec<3>::Zero(), 1.0, 1.0, 1.0, 1.0, 0.4 * hu(rng), id, ParticleKind::fluid);
                id += 3;  // not the index: the sort's tie-break must use the id
            }
    return p;
}

Box<3> periodic_box(double side) {
    Box<3> b;
    b.lo = Vec<3>::Zero();
    b.hi = Vec<3>::Constant(side);
    b.periodic = {true, true, true};
    return b;
}

double support(double h) { return GaussianKernel<3>::support(h); }

}  // namespace

TEST_CASE("the distributed sort is the serial spatial sort") {
    const Comm& comm = Comm::world();
    REQUIRE(comm.size() > 1);
    Particles<3> serial = cloud(12);
    Particles<3> p = serial;
    spatial_sort(serial, 0.7);
    Domain<3> dom(comm, periodic_box(12));
    dom.distribute(p);
    dom.sort(p, 0.7);
    CHECK(p.size() < serial.size());  // a share each
    const Particles<3> all = dom.gather(p);
    if (comm.root()) {
        REQUIRE(all.size() == serial.size());
        CHECK(all.id == serial.id);
        bool same_x = true;
        for (std::size_t i = 0; i < all.size(); ++i) same_x = same_x && all.x[i] == serial.x[i] && all.h[i] == serial.h[i];
        CHECK(same_x);
    }
}

TEST_CASE("the halo holds every particle that interacts with a rank's own, as a brute-force search finds them") {
    const Comm& comm = Comm::world();
    const Box<3> box = periodic_box(10);
    Particles<3> global = cloud(10);
    Particles<3> p = global;
    Domain<3> dom(comm, box);
    dom.distribute(p);
    dom.sort(p, 0.5);
    dom.exchange_halo(p, support);
    std::vector<std::uint64_t> local_ids(p.id);
    std::sort(local_ids.begin(), local_ids.end());
    std::size_t missing = 0, own = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
        if (dom.is_halo(a)) continue;
        ++own;
        for (std::size_t b = 0; b < global.size(); ++b) {
            const double r = box.displacement(p.x[a], global.x[b]).norm();
            // partners (support of the larger h) and the density's candidates (margin 1.05)
            if (r < std::max(support(std::max(p.h[a], global.h[b])), 1.05 * support(p.h[a])) &&
                !std::binary_search(local_ids.begin(), local_ids.end(), global.id[b]))
                ++missing;
        }
    }
    CHECK(own > 0);
    CHECK(missing == 0);
    CHECK(comm.sum(own) == global.size());
    // the local arrays are a subsequence of the global order (keys ascending)
    bool ascending = true;
    for (std::size_t i = 1; i < p.size(); ++i) ascending = ascending && dom.key(i - 1) < dom.key(i);
    CHECK(ascending);
}

TEST_CASE("boundary rules on the gathered particles give the serial IDs and order") {
    const Comm& comm = Comm::world();
    const Box<3> box = periodic_box(8);
    // rules as an inlet and an outlet apply them: in index order, new particles with the next
    // ids, removals in one compaction
    auto rules = [](Particles<3>& q, std::uint64_t& next_id) {
        const std::size_t n = q.size();
        std::vector<std::uint8_t> remove(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            if (q.x[i][2] < 1.0) q.append(q.x[i] + Vec<3>(0, 0, 4.0), q.v[i], q.m[i], 1, 1, 1, q.h[i], next_id++, ParticleKind::fluid);
            if (q.x[i][0] > 7.0) remove[i] = 1;
        }
        remove.resize(q.size(), 0);
        q.compact(remove);
    };
    Particles<3> serial = cloud(8);
    Particles<3> p = serial;
    std::uint64_t serial_next = 5000, next = 5000;
    spatial_sort(serial, 0.5);
    rules(serial, serial_next);
    Domain<3> dom(comm, box);
    dom.distribute(p);
    dom.sort(p, 0.5);
    dom.apply_globally(p, [&](Particles<3>& q) { rules(q, next); });
    const Particles<3> all = dom.gather(p);
    if (comm.root()) {
        CHECK(next == serial_next);
        CHECK(all.id == serial.id);
    }
    // and a second round keeps the order (the new particles hold the last keys)
    dom.apply_globally(p, [&](Particles<3>& q) { rules(q, next); });
    rules(serial, serial_next);
    const Particles<3> again = dom.gather(p);
    if (comm.root()) CHECK(again.id == serial.id);
}

namespace {

// Rows [first, first + n) of a snapshot of distinct values, with the origin array.
io::SnapshotData snapshot_rows(std::size_t first, std::size_t n) {
    io::SnapshotData s;
    s.time = 0.25;
    s.dimension = 3;
    s.box_size = {1, 2, 3};
    s.periodic = {1, 0, 1};
    s.scheme = "rsph";
    for (std::size_t i = first; i < first + n; ++i) {
        const double x = static_cast<double>(i);
        for (int k = 0; k < 3; ++k) {
            s.coordinates.push_back(x + 0.1 * k);
            s.velocities.push_back(-x - 0.1 * k);
        }
        s.masses.push_back(1 + x);
        s.densities.push_back(2 + x);
        s.pressures.push_back(3 + x);
        s.internal_energies.push_back(4 + x);
        s.smoothing_lengths.push_back(5 + x);
        s.ids.push_back(100 + i);
        s.origin.push_back(static_cast<std::int32_t>(i % 3));
    }
    return s;
}

}  // namespace

TEST_CASE("a snapshot the ranks write together is the one a single process writes") {
    const Comm& comm = Comm::world();
    namespace fs = std::filesystem;
    const fs::path dir = comm.broadcast(comm.root() ? fs::temp_directory_path() / ("rsph_mpi_" + std::to_string(::getpid())) : fs::path(), 0).c_str();
    if (comm.root()) fs::create_directories(dir);
    // rank r holds 5r rows after the lower ranks' (rank 0 none: a rank without rows takes part too)
    const std::size_t mine = 5 * static_cast<std::size_t>(comm.rank());
    const std::size_t first = comm.exclusive_sum(mine);
    const std::size_t total = comm.sum(mine);
    const io::SnapshotData rows = snapshot_rows(first, mine);
    const io::SnapshotShare share = snapshot_share(comm, rows);
    CHECK(share.offset == first);
    CHECK(share.total == total);
    CHECK(share.origin);
    io::write_snapshot(dir / "together.h5", rows, share);
    comm.any(false);  // every rank has written before rank 0 reads
    if (comm.root()) {
        io::write_snapshot(dir / "alone.h5", snapshot_rows(0, total));
        const io::SnapshotData a = io::read_snapshot(dir / "alone.h5");
        const io::SnapshotData b = io::read_snapshot(dir / "together.h5");
        CHECK(b.ids == a.ids);
        CHECK(b.coordinates == a.coordinates);
        CHECK(b.velocities == a.velocities);
        CHECK(b.masses == a.masses);
        CHECK(b.densities == a.densities);
        CHECK(b.pressures == a.pressures);
        CHECK(b.internal_energies == a.internal_energies);
        CHECK(b.smoothing_lengths == a.smoothing_lengths);
        CHECK(b.origin == a.origin);
        CHECK(b.time == a.time);
        CHECK(b.box_size == a.box_size);
        CHECK(b.periodic == a.periodic);
        CHECK(b.scheme == a.scheme);
    }
    // a folder that does not exist: every rank fails alike, none waits, nothing is left
    std::string message;
    try {
        io::write_snapshot(dir / "missing" / "s.h5", rows, snapshot_share(comm, rows));
    } catch (const io::WriteError& e) {
        message = e.what();
    }
    CHECK(message.find("missing/s.h5") != std::string::npos);
    CHECK(comm.broadcast(message, 0) == message);
    comm.any(false);
    if (comm.root()) fs::remove_all(dir);
}

int main(int argc, char** argv) {
    Comm::init(&argc, &argv);
    doctest::Context ctx(argc, argv);
    const int rc = ctx.run();
    // every rank's verdict: a failure on any rank fails the test
    const bool failed = Comm::world().any(rc != 0);
    Comm::finalize();
    return failed ? 1 : 0;
}
