#include "distributed/snapshot_share.hpp"

#include <cmath>
#include <stdexcept>

// The parallel build of HDF5 declares its MPI-IO driver here (and includes mpi.h).
#include <hdf5.h>

namespace rsph {

io::SnapshotShare snapshot_share(const Comm& comm, const io::SnapshotData& mine) {
    const std::uint64_t rows = mine.size();
    if (!comm.distributed()) return io::SnapshotShare::whole(mine);
    io::SnapshotShare share;
    share.offset = comm.exclusive_sum(rows);
    share.total = comm.sum(rows);
    share.root = comm.root();
    share.origin = comm.any(!mine.origin.empty());
    share.use_mpi_io = [](std::int64_t access, std::int64_t transfer) {
        if (H5Pset_fapl_mpio(access, MPI_COMM_WORLD, MPI_INFO_NULL) < 0)
            throw std::runtime_error("cannot open the file through MPI-IO");
        if (H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE) < 0)
            throw std::runtime_error("cannot make the transfers collective");
    };
    share.agree = [&comm](const std::optional<std::string>& failure) -> std::optional<std::string> {
        if (!comm.any(failure.has_value())) return std::nullopt;
        const double first = comm.min(failure ? static_cast<double>(comm.rank()) : HUGE_VAL);
        return comm.broadcast(failure.value_or(std::string()), static_cast<int>(first));
    };
    return share;
}

}  // namespace rsph
