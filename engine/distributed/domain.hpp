#pragma once
// Domain decomposition over the ranks of a distributed run, made so that every rank computes its
// particles bitwise as one process computes them:
//  - One global order. Every rank's arrays (its own particles and its halo copies) are a
//    subsequence of the order one process keeps, tracked by a global key per particle (gkey);
//    the stages' sums run over ascending candidate lists (neighbours/candidates.hpp), so a rank's
//    sums over the same partners run in the same order.
//  - The spatial sort is the serial one (core/spatial_sort.hpp): the same lower corner (an exact
//    MIN), the same cell (the sum of h in the serial order, Comm::ordered_sum), the same keys;
//    each rank then owns one range of keys, chosen by the measured cost (candidate-list lengths
//    summed, integers), and the particles migrate to their owners.
//  - Halos. After a sort every rank receives a copy of each particle of another rank within
//    (margin + skin) * support(max(h_b, h_max of the block)) of one of its blocks of consecutive
//    particles. At each later neighbour stage the copies take their owners' state and are kept
//    while they hold every particle within margin * support of the blocks' current boxes (else
//    new ones are chosen). After the density stage every rank checks that the copies covered what
//    the stage read (every candidate radius, and every own particle whose h grew past the
//    margin): if not, the stage is undone and redone with a wider margin. The copies carry the
//    full state and are refreshed after the density stage, after each layer of ghost states that
//    reads the one before, and after the gradients; the density stage and the integration skip
//    them, the other stages compute them too, and only the owners' values are kept.
//  - The time step is an exact MIN over the ranks; a halo copy's own dt is never smaller than
//    its owner's (its signal speed is a maximum over fewer partners), so it cannot lower it.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "core/spatial_sort.hpp"
#include "distributed/comm.hpp"
#include "distributed/particle_buffer.hpp"
#include "neighbours/candidates.hpp"
#include "stages/gradients.hpp"

namespace rsph {

// What the decomposition did over a run, for `rsph bench` and summary.json.
struct DomainStats {
    std::uint64_t exchanges = 0;   // halo exchanges (new copies chosen)
    std::uint64_t kept = 0;        // neighbour stages that kept the copies (refreshed them)
    std::uint64_t widened = 0;     // density stages redone with a wider halo
    std::uint64_t sorts = 0;       // global sorts (with migration)
    double owned_sum = 0.0;        // own particles, summed over the exchanges
    double halo_sum = 0.0;         // halo copies, summed over the exchanges
    double exchange_seconds = 0.0; // in exchanges, refreshes, sorts and reductions
    double halo_fraction() const { return owned_sum > 0.0 ? halo_sum / owned_sum : 0.0; }
};

template <int D>
class Domain {
public:
    Domain(const Comm& comm, const Box<D>& box) : comm_(comm), box_(box) {}

    const Comm& comm() const { return comm_; }
    const DomainStats& stats() const { return stats_; }

    // Every rank holds the same particles (the case's layout, or a checkpoint's): keep a
    // contiguous share of their order, which is the global order until the first sort.
    void distribute(Particles<D>& p) {
        const std::size_t n = p.size();
        const auto R = static_cast<std::size_t>(comm_.size()), r = static_cast<std::size_t>(comm_.rank());
        const std::size_t b = n * r / R, e = n * (r + 1) / R;
        std::vector<std::uint8_t> remove(n, 1);
        std::fill(remove.begin() + static_cast<std::ptrdiff_t>(b), remove.begin() + static_cast<std::ptrdiff_t>(e), 0);
        p.compact(remove);
        ++p.generation;
        gkey_.resize(e - b);
        std::iota(gkey_.begin(), gkey_.end(), static_cast<std::uint64_t>(b));
        halo_.assign(e - b, 0);
        cost_.assign(e - b, 1);
        next_key_ = n;
        halo_valid_ = false;
    }

    bool has_halo() const { return std::find(halo_.begin(), halo_.end(), 1) != halo_.end(); }
    bool is_halo(std::size_t i) const { return halo_[i] != 0; }
    // Halo copies per own particle, now.
    double halo_fraction_now() const {
        const auto copies = static_cast<double>(std::count(halo_.begin(), halo_.end(), 1));
        return copies / std::max(1.0, static_cast<double>(halo_.size()) - copies);
    }
    std::size_t own_count() const { return static_cast<std::size_t>(std::count(halo_.begin(), halo_.end(), 0)); }
    std::size_t global_count() const { return comm_.sum(own_count()); }

    // The sum of every particle's h in the global order, and their count: what the serial sort's
    // cell is computed from (graph/step_stages.hpp). Called without halo copies, when the owned
    // ranges are contiguous in the global order (between sorts nothing reorders them).
    std::pair<double, std::size_t> h_sum(const Particles<D>& p) const {
        return {comm_.ordered_sum(p.h), comm_.sum(p.size())};
    }

    // The serial spatial_sort's order of all particles, each rank keeping a range of it.
    void sort(Particles<D>& p, double cell) {
        const auto t0 = std::chrono::steady_clock::now();
        ++stats_.sorts;
        std::vector<double> lo_v(D, std::numeric_limits<double>::infinity());
        for (const auto& x : p.x)
            for (int k = 0; k < D; ++k) lo_v[static_cast<std::size_t>(k)] = std::min(lo_v[static_cast<std::size_t>(k)], x[k]);
        comm_.min(lo_v);
        Vec<D> lo;
        for (int k = 0; k < D; ++k) lo[k] = lo_v[static_cast<std::size_t>(k)];
        std::vector<std::uint64_t> keys = order_by_key(p, lo, cell);
        // Splitters: the smallest key below which the cost reaches r/R of the total, found by
        // bisection of the key range (64 rounds, every splitter at once).
        const auto R = static_cast<std::size_t>(comm_.size());
        std::vector<std::uint64_t> prefix(p.size() + 1, 0);
        for (std::size_t i = 0; i < p.size(); ++i) prefix[i + 1] = prefix[i] + cost_[i];
        const std::uint64_t total = comm_.sum(prefix.back());
        std::vector<std::uint64_t> s_lo(R - 1, 0), s_hi(R - 1, std::numeric_limits<std::uint64_t>::max());
        for (int round = 0; round < 64; ++round) {
            std::vector<std::uint64_t> mid(R - 1), below(R - 1);
            for (std::size_t s = 0; s + 1 < R; ++s) {
                mid[s] = s_lo[s] + (s_hi[s] - s_lo[s]) / 2;
                below[s] = prefix[static_cast<std::size_t>(std::lower_bound(keys.begin(), keys.end(), mid[s]) - keys.begin())];
            }
            comm_.sum(below);
            for (std::size_t s = 0; s + 1 < R; ++s) {
                const std::uint64_t target = total / R * (s + 1) + total % R * (s + 1) / R;
                if (below[s] >= target)
                    s_hi[s] = mid[s];
                else
                    s_lo[s] = std::min(mid[s] + 1, s_hi[s]);
            }
        }
        // Migrate: the keys are sorted, so each owner's particles are one run.
        std::vector<std::vector<char>> send(R);
        std::size_t begin = 0;
        for (std::size_t r = 0; r < R; ++r) {
            std::size_t end = r + 1 < R ? static_cast<std::size_t>(std::lower_bound(keys.begin(), keys.end(), s_lo[r]) - keys.begin())
                                        : p.size();
            end = std::max(end, begin);
            std::vector<std::uint32_t> idx(end - begin);
            std::iota(idx.begin(), idx.end(), static_cast<std::uint32_t>(begin));
            pack_particles(send[r], p, idx, cost_);
            begin = end;
        }
        comm_.exchange(send, in_);
        const auto& recv = in_;
        Particles<D> mine;
        cost_.clear();
        for (const auto& buf : recv) {
            std::size_t at = 0;
            unpack_particles(buf, at, mine, cost_);
        }
        mine.generation = p.generation + 1;
        p = std::move(mine);
        order_by_key(p, lo, cell);
        gkey_.resize(p.size());
        std::iota(gkey_.begin(), gkey_.end(), comm_.exclusive_sum(p.size()));
        halo_.assign(p.size(), 0);
        next_key_ = comm_.sum(p.size());
        stats_.exchange_seconds += seconds_since(t0);
    }

    // Receive the halo copies (own particles only on entry), in the global order among them.
    template <class Support>
    void exchange_halo(Particles<D>& p, Support&& support) {
        const auto t0 = std::chrono::steady_clock::now();
        ++stats_.exchanges;
        const std::size_t n = p.size();
        const auto R = static_cast<std::size_t>(comm_.size()), me = static_cast<std::size_t>(comm_.rank());
        const double select = margin_ + skin;  // the skin lets the copies serve several steps (keep_halo)
        make_blocks(p, support, select);
        send_.assign(R, {});
        for_each_within_reach(p, support, select, [&](std::size_t r, std::size_t i) {
            send_[r].push_back(static_cast<std::uint32_t>(i));
            return false;
        });
        auto& out = reset_out(R);
        for (std::size_t r = 0; r < R; ++r)
            if (r != me) pack_particles(out[r], p, send_[r], gkey_);
        comm_.exchange(out, in_);
        const auto& in = in_;
        std::vector<std::size_t> from(R + 1, n);
        for (std::size_t r = 0; r < R; ++r) {
            from[r] = p.size();
            if (r == me) continue;
            std::size_t at = 0;
            unpack_particles(in[r], at, p, gkey_);
        }
        from[R] = p.size();
        halo_.resize(p.size(), 1);
        cost_.resize(p.size(), 0);
        // Merge into the global order; the send lists and the copies' places follow.
        std::vector<std::uint32_t> order(p.size());
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return gkey_[a] < gkey_[b]; });
        std::vector<std::uint32_t> place(p.size());
        for (std::size_t j = 0; j < order.size(); ++j) place[order[j]] = static_cast<std::uint32_t>(j);
        permute(p, order);
        for (auto& sl : send_)
            for (auto& i : sl) i = place[i];
        recv_.assign(R, {});
        for (std::size_t r = 0; r < R; ++r)
            if (r != me)
                for (std::size_t i = from[r]; i < from[r + 1]; ++i) recv_[r].push_back(place[i]);
        // this rank's blocks again, in the merged arrays and with the reach the checks use
        make_own_blocks(p, support, margin_);
        halo_valid_ = true;
        stats_.owned_sum += static_cast<double>(n);
        stats_.halo_sum += static_cast<double>(p.size() - n);
        stats_.exchange_seconds += seconds_since(t0);
    }

    // Between sorts: the halo copies take their owners' state (which the integration left alone),
    // the lists' record of motion grows by each copy's displacement, and every rank checks that
    // its copies still hold every particle within the reach of its blocks, as a new exchange
    // would select them. False (every rank agreeing) when they do not: then exchange afresh.
    template <class Support>
    bool keep_halo(Particles<D>& p, NeighbourCandidates& cand, Support&& support) {
        if (!halo_valid_) return false;
        const auto t0 = std::chrono::steady_clock::now();
        const auto R = static_cast<std::size_t>(comm_.size());
        std::vector<Vec<D>> before;
        for (std::size_t r = 0; r < R; ++r)
            for (const std::uint32_t i : recv_[r]) before.push_back(p.x[i]);
        refresh(p);
        if (cand.moved.size() == p.size()) {
            std::size_t k = 0;
            for (std::size_t r = 0; r < R; ++r)
                for (const std::uint32_t i : recv_[r]) cand.moved[i] += box_.displacement(p.x[i], before[k++]).norm();
        }
        make_blocks(p, support, margin_);
        bool missing = false;
        for_each_within_reach(p, support, margin_, [&](std::size_t r, std::size_t i) {
            missing = !std::binary_search(send_[r].begin(), send_[r].end(), static_cast<std::uint32_t>(i));
            return missing;
        });
        missing = comm_.any(missing);
        stats_.exchange_seconds += seconds_since(t0);
        if (!missing) ++stats_.kept;
        return !missing;
    }

    const std::uint8_t* halo_mask() const { return halo_.data(); }

    void save(const Particles<D>& p) { saved_ = p; }
    void restore(Particles<D>& p) { p = saved_; }
    void widen() {
        margin_ *= 1.5;
        ++stats_.widened;
    }

    // After the density stage: whether the halo covered what it read (see the top), every rank
    // agreeing; if so the halo copies take their owners' new state. `h_before` is h as it was
    // when the halo was chosen (the saved state).
    template <class Support>
    bool complete_after_density(Particles<D>& p, const NeighbourCandidates& cand, Support&& support) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto R = static_cast<std::size_t>(comm_.size()), me = static_cast<std::size_t>(comm_.rank());
        bool short_of = false;
        for (std::size_t i = 0; i < p.size() && !short_of; ++i) {
            if (halo_[i]) continue;
            const Block& b = own_blocks_[static_cast<std::size_t>(member_block_[i])];
            if (cand.radius[i] > b.reach) short_of = true;
            cost_[i] = cand.list[i].size();
            const double grown = support(p.h[i]);
            if (grown <= margin_ * support(saved_.h[i])) continue;
            for (std::size_t r = 0; r < R && !short_of; ++r) {
                if (r == me || std::binary_search(send_[r].begin(), send_[r].end(), static_cast<std::uint32_t>(i))) continue;
                for (const Block& q : blocks_[r])
                    if (point_gap2(p.x[i], q) < grown * grown) {
                        short_of = true;
                        break;
                    }
            }
        }
        if (comm_.any(short_of)) {
            stats_.exchange_seconds += seconds_since(t0);
            return false;
        }
        refresh(p);
        stats_.exchange_seconds += seconds_since(t0);
        return true;
    }

    // Halo copies take their owners' values of the given per-particle arrays.
    template <class... T>
    void refresh_values(std::vector<T>&... arrays) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto R = static_cast<std::size_t>(comm_.size()), me = static_cast<std::size_t>(comm_.rank());
        auto& out = reset_out(R);
        for (std::size_t r = 0; r < R; ++r) {
            if (r == me) continue;
            (
                [&](const auto& a) {
                    for (const std::uint32_t i : send_[r]) detail::put(out[r], a[i]);
                }(arrays),
                ...);
        }
        comm_.exchange(out, in_);
        const auto& in = in_;
        for (std::size_t r = 0; r < R; ++r) {
            if (r == me) continue;
            std::size_t at = 0;
            (
                [&](auto& a) {
                    using V = typename std::remove_reference_t<decltype(a)>::value_type;
                    for (const std::uint32_t i : recv_[r]) a[i] = detail::take<V>(in[r], at);
                }(arrays),
                ...);
        }
        stats_.exchange_seconds += seconds_since(t0);
    }

    void refresh_gradients(PrimitiveGradients<D>& g) { refresh_values(g.rho, g.p, g.v); }

    // Remove the halo copies (after the integration: their motion was computed without all
    // their partners).
    void drop_halo(Particles<D>& p) {
        halo_valid_ = false;
        if (!has_halo()) return;
        p.compact(halo_);
        compact_extra(gkey_);
        compact_extra(cost_);
        halo_.assign(p.size(), 0);
        send_.clear();
        recv_.clear();
    }

    double min(double v) {
        const auto t0 = std::chrono::steady_clock::now();
        v = comm_.min(v);
        stats_.exchange_seconds += seconds_since(t0);
        return v;
    }

    // Rank 0: every rank's own particles in the global order (the particles one process holds);
    // elsewhere empty.
    Particles<D> gather(Particles<D>& p) const {
        std::vector<std::uint32_t> own;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!halo_[i]) own.push_back(static_cast<std::uint32_t>(i));
        std::vector<char> buf;
        pack_particles(buf, p, own, gkey_);
        std::vector<std::vector<char>> all;
        comm_.gather(buf, all);
        Particles<D> g;
        if (!comm_.root()) return g;
        std::vector<std::uint64_t> keys;
        for (const auto& b : all) {
            std::size_t at = 0;
            unpack_particles(b, at, g, keys);
        }
        // The ranks hold consecutive ranges in rank order, each in the global order, so the
        // concatenation is the global order; the keys say so, or the decomposition is broken.
        if (!std::is_sorted(keys.begin(), keys.end()))
            throw std::logic_error("distributed run: the ranks' particles are not in the global order");
        return g;
    }

    // Run a case's boundary rules (which may add, remove and move particles, in index order,
    // with global rules such as batch deletion) on every rank's own particles at once, as one
    // process runs them: gathered to rank 0 in the global order, changed there, sent back. A
    // particle keeps its rank and key (found by its id, unique and stable); new ones, appended
    // after all others as one process appends them, go to the last rank with the next keys, so
    // every rank's particles stay one contiguous range of the global order. Where a rank's
    // particles come back the same ones in the same order, with new ones after them, they are
    // written in place and the new ones appended (the neighbour lists stay valid, as on one
    // process); otherwise its halo copies are dropped and its arrays replaced.
    template <class F>
    void apply_globally(Particles<D>& p, F&& rules) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto R = static_cast<std::size_t>(comm_.size());
        std::vector<std::uint32_t> own;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!halo_[i]) own.push_back(static_cast<std::uint32_t>(i));
        const std::vector<std::int32_t> rank(p.size(), comm_.rank());
        buf_.clear();
        pack_particles(buf_, p, own, gkey_, cost_, rank);
        comm_.gather(buf_, got_);
        const auto& got = got_;
        auto& out = reset_out(R);
        if (comm_.root()) {
            Particles<D>& g = gathered_;
            g.resize(0);  // capacity kept from the last step
            std::vector<std::uint64_t> keys, costs;
            std::vector<std::int32_t> owners;
            for (const auto& b : got) {
                std::size_t at = 0;
                unpack_particles(b, at, g, keys, costs, owners);
            }
            // ranks hold contiguous ranges in rank order: the concatenation is the global order
            struct Known {
                std::uint64_t id, key, cost;
                std::int32_t owner;
            };
            std::vector<Known> known(g.size());
            for (std::size_t i = 0; i < g.size(); ++i) known[i] = {g.id[i], keys[i], costs[i], owners[i]};
            std::sort(known.begin(), known.end(), [](const Known& a, const Known& b) { return a.id < b.id; });
            stats_.exchange_seconds += seconds_since(t0);
            rules(g);
            const auto t1 = std::chrono::steady_clock::now();
            std::vector<std::vector<std::uint32_t>> mine(R);
            keys.resize(g.size());
            costs.resize(g.size());
            for (std::size_t i = 0; i < g.size(); ++i) {
                const auto it = std::lower_bound(known.begin(), known.end(), g.id[i],
                                                 [](const Known& k, std::uint64_t id) { return k.id < id; });
                if (it != known.end() && it->id == g.id[i]) {
                    keys[i] = it->key, costs[i] = it->cost;
                    mine[static_cast<std::size_t>(it->owner)].push_back(static_cast<std::uint32_t>(i));
                } else {
                    keys[i] = next_key_++, costs[i] = 1;
                    mine[R - 1].push_back(static_cast<std::uint32_t>(i));
                }
            }
            for (std::size_t r = 0; r < R; ++r) pack_particles(out[r], g, mine[r], keys, costs);
            stats_.exchange_seconds += seconds_since(t1);
        }
        const auto t2 = std::chrono::steady_clock::now();
        comm_.exchange(out, in_);
        const auto& back = in_;
        Particles<D>& q = returned_;
        q.resize(0);
        std::vector<std::uint64_t> keys, costs;
        std::size_t at = 0;
        unpack_particles(back[0], at, q, keys, costs);
        bool same = q.size() >= own.size();
        for (std::size_t k = 0; k < own.size() && same; ++k) same = q.id[k] == p.id[own[k]];
        if (!comm_.any(!same)) {  // every rank alike, so that they keep or drop their copies together
            std::vector<std::uint32_t> first(own.size()), rest(q.size() - own.size());
            std::iota(first.begin(), first.end(), 0u);
            std::iota(rest.begin(), rest.end(), static_cast<std::uint32_t>(own.size()));
            std::vector<char> b;
            pack_particles(b, q, first);
            unpack_into(b, p, own);
            b.clear();
            pack_particles(b, q, rest, keys, costs);
            const std::uint64_t generation = p.generation;  // appending keeps every index
            std::size_t at2 = 0;
            unpack_particles(b, at2, p, gkey_, cost_);
            p.generation = generation;
            halo_.resize(p.size(), 0);
        } else {
            q.generation = p.generation + 1;
            p = q;
            gkey_ = std::move(keys);
            cost_ = std::move(costs);
            halo_.assign(p.size(), 0);
            send_.clear();
            recv_.clear();
            halo_valid_ = false;
        }
        stats_.exchange_seconds += seconds_since(t2);
    }

    // The global key of local particle i (the first bad particle is named by the lowest).
    std::uint64_t key(std::size_t i) const { return gkey_[i]; }

private:
    static constexpr std::size_t block_size = 64;
    static constexpr double skin = 0.25;  // in supports, beyond margin_, when copies are chosen
    struct Block {
        std::size_t first = 0, last = 0;  // its members: own_idx_[first, last)
        Vec<D> lo, hi;
        double reach = 0.0;  // margin * support of the block's largest h
    };

    // This rank's blocks of consecutive own particles (own_idx_[first, last)), reach = margin *
    // support of the block's largest h.
    // visit(r, i) for each own particle i within reach of rank r's blocks (made by make_blocks with
    // this scale): a gap below the larger of scale x support(h_i) and the block's reach. Blocks
    // far from an own block are passed over whole. Stops where visit returns true.
    template <class Support, class Visit>
    void for_each_within_reach(const Particles<D>& p, Support&& support, double scale, Visit&& visit) const {
        const auto R = static_cast<std::size_t>(comm_.size()), me = static_cast<std::size_t>(comm_.rank());
        std::vector<const Block*> near;
        for (const Block& B : own_blocks_) {
            for (std::size_t r = 0; r < R; ++r) {
                if (r == me) continue;
                near.clear();
                for (const Block& b : blocks_[r]) {
                    const double reach = std::max(B.reach, b.reach);
                    if (box_gap2(B, b) < reach * reach) near.push_back(&b);
                }
                if (near.empty()) continue;
                for (std::size_t k = B.first; k < B.last; ++k) {
                    const std::size_t i = own_idx_[k];
                    const double own = scale * support(p.h[i]);
                    for (const Block* b : near) {
                        const double reach = std::max(own, b->reach);
                        if (point_gap2(p.x[i], *b) < reach * reach) {
                            if (visit(r, i)) return;
                            break;
                        }
                    }
                }
            }
        }
    }

    template <class Support>
    void make_own_blocks(const Particles<D>& p, Support&& support, double margin) {
        own_idx_.clear();
        for (std::size_t i = 0; i < p.size(); ++i)
            if (!halo_[i]) own_idx_.push_back(static_cast<std::uint32_t>(i));
        own_blocks_.clear();
        member_block_.assign(p.size(), -1);
        for (std::size_t b0 = 0; b0 < own_idx_.size(); b0 += block_size) {
            Block bl;
            bl.first = b0;
            bl.last = std::min(own_idx_.size(), b0 + block_size);
            bl.lo = bl.hi = p.x[own_idx_[b0]];
            for (std::size_t k = b0; k < bl.last; ++k) {
                const std::size_t i = own_idx_[k];
                bl.lo = bl.lo.cwiseMin(p.x[i]);
                bl.hi = bl.hi.cwiseMax(p.x[i]);
                bl.reach = std::max(bl.reach, margin * support(p.h[i]));
                member_block_[i] = static_cast<int>(own_blocks_.size());
            }
            own_blocks_.push_back(bl);
        }
    }
    // ... and every rank's (blocks_).
    template <class Support>
    void make_blocks(const Particles<D>& p, Support&& support, double margin) {
        make_own_blocks(p, support, margin);
        std::vector<char> bytes(own_blocks_.size() * sizeof(Block));
        if (!own_blocks_.empty()) std::memcpy(bytes.data(), static_cast<const void*>(own_blocks_.data()), bytes.size());
        const auto all = comm_.all_gather(bytes);
        blocks_.assign(all.size(), {});
        for (std::size_t r = 0; r < all.size(); ++r) {
            blocks_[r].resize(all[r].size() / sizeof(Block));
            if (!blocks_[r].empty()) std::memcpy(static_cast<void*>(blocks_[r].data()), all[r].data(), all[r].size());
        }
    }

    // The per-rank send buffers, emptied, their capacity kept: a step's exchanges are alike, and
    // fresh buffers of megabytes would be fresh pages (mmap) to fault in every time.
    std::vector<std::vector<char>>& reset_out(std::size_t ranks) {
        out_.resize(ranks);
        for (auto& b : out_) b.clear();
        return out_;
    }

    static double seconds_since(std::chrono::steady_clock::time_point t0) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }

    // Squared distance from x to the box of b (nearest image on periodic axes).
    double point_gap2(const Vec<D>& x, const Block& b) const {
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) {
            double g = gap(x[k], x[k], b.lo[k], b.hi[k]);
            if (box_.periodic[k]) {
                const double L = box_.hi[k] - box_.lo[k];
                g = std::min({g, gap(x[k] - L, x[k] - L, b.lo[k], b.hi[k]), gap(x[k] + L, x[k] + L, b.lo[k], b.hi[k])});
            }
            d2 += g * g;
        }
        return d2;
    }
    double box_gap2(const Block& a, const Block& b) const {
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) {
            double g = gap(a.lo[k], a.hi[k], b.lo[k], b.hi[k]);
            if (box_.periodic[k]) {
                const double L = box_.hi[k] - box_.lo[k];
                g = std::min({g, gap(a.lo[k] - L, a.hi[k] - L, b.lo[k], b.hi[k]), gap(a.lo[k] + L, a.hi[k] + L, b.lo[k], b.hi[k])});
            }
            d2 += g * g;
        }
        return d2;
    }
    static double gap(double lo1, double hi1, double lo2, double hi2) { return std::max({0.0, lo2 - hi1, lo1 - hi2}); }

    // Sort the own arrays (and the costs) by (Morton key, id), as spatial_sort does; the keys in that order.
    std::vector<std::uint64_t> order_by_key(Particles<D>& p, const Vec<D>& lo, double cell) {
        const std::size_t n = p.size();
        const std::vector<MortonEntry> e = morton_order(p, lo, cell);
        std::vector<std::uint32_t> order(n);
        std::vector<std::uint64_t> keys(n);
        for (std::size_t j = 0; j < n; ++j) order[j] = e[j].index, keys[j] = e[j].key;
        halo_.assign(n, 0);
        gkey_.assign(n, 0);
        permute(p, order);
        return keys;
    }

    // Reorder the local arrays and the decomposition's own: element j takes element order[j].
    void permute(Particles<D>& p, const std::vector<std::uint32_t>& order) {
        auto apply = [&](auto& arr) {
            std::remove_reference_t<decltype(arr)> s(arr.size());
            for (std::size_t j = 0; j < order.size(); ++j) s[j] = arr[order[j]];
            arr.swap(s);
        };
        p.for_each_array(apply);
        apply(gkey_);
        apply(halo_);
        apply(cost_);
        ++p.generation;
    }

    template <class T>
    void compact_extra(std::vector<T>& a) const {
        std::size_t k = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!halo_[i]) a[k++] = a[i];
        a.resize(k);
    }

public:
    // Halo copies take their owners' full state.
    void refresh(Particles<D>& p) {
        const auto R = static_cast<std::size_t>(comm_.size()), me = static_cast<std::size_t>(comm_.rank());
        auto& out = reset_out(R);
        for (std::size_t r = 0; r < R; ++r)
            if (r != me) pack_particles(out[r], p, send_[r]);
        comm_.exchange(out, in_);
        for (std::size_t r = 0; r < R; ++r)
            if (r != me) unpack_into(in_[r], p, recv_[r]);
    }

private:
    const Comm& comm_;
    Box<D> box_;
    double margin_ = 1.25;  // halo reach in supports (see the top); widened when it falls short
    bool halo_valid_ = false;  // the copies of the last exchange are in place (the same on every rank)
    std::vector<std::uint64_t> gkey_;  // global order key of each local particle
    std::uint64_t next_key_ = 0;       // the key of the next particle appended (rank 0 assigns them)
    std::vector<std::uint8_t> halo_;   // 1: a copy of another rank's particle
    std::vector<std::uint64_t> cost_;  // candidates at the last density stage (the balance's weight)
    std::vector<Block> own_blocks_;
    std::vector<std::vector<Block>> blocks_;       // every rank's, at the last exchange
    std::vector<std::vector<std::uint32_t>> send_;  // own particles copied to each rank (local indices, ascending)
    std::vector<std::vector<std::uint32_t>> recv_;  // where each rank's copies are (in its send order)
    std::vector<int> member_block_;                 // own particle -> own block
    std::vector<std::uint32_t> own_idx_;            // local indices of the own particles, ascending
    Particles<D> saved_;
    Particles<D> gathered_, returned_;  // apply_globally's, kept between steps
    DomainStats stats_;
    std::vector<std::vector<char>> out_, in_, got_;  // exchange buffers, kept between calls
    std::vector<char> buf_;
};

}  // namespace rsph
