#pragma once
// A distributed run's snapshots, written by every rank together through parallel HDF5 (MPI-IO,
// collective transfers): each rank writes its own particles' rows, and the file is the one a
// single process writes of all of them (io/snapshot.hpp). No rank holds more than its share.
#include <cstdint>
#include <filesystem>
#include <string>

#include "distributed/comm.hpp"
#include "io/particle_snapshot.hpp"
#include "io/snapshot.hpp"
#include "io/xdmf.hpp"

namespace rsph {

// This rank's share of a snapshot of which it holds the rows `mine`, the rows after the lower
// ranks' (the ranks hold consecutive ranges of the global order); on one process, all of them.
// Collective: every rank calls it.
io::SnapshotShare snapshot_share(const Comm& comm, const io::SnapshotData& mine);

// Writes a snapshot of a run's fluid particles into `file` (in a distributed run every rank its own
// particles, the halo copies left out) and returns its entry of the XDMF index.
template <class Context>
io::XdmfEntry write_particle_snapshot(const Context& cx, const std::filesystem::path& file, const std::string& scheme,
                                      const io::UnitSystem& units) {
    io::SnapshotData s = io::to_snapshot(cx.parts, cx.time, cx.box, scheme, cx.domain ? cx.domain->halo_mask() : nullptr);
    s.units = units;
    const io::SnapshotShare share = snapshot_share(Comm::world(), s);
    io::write_snapshot(file, s, share);
    return {file.filename().string(), s.time, share.total, s.dimension, share.origin};
}

}  // namespace rsph
