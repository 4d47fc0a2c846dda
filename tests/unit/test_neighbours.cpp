// Neighbour search against brute force: the kd-tree radius query (minimum image on periodic
// axes), the candidate lists (per particle and per group, ascending) and the partners found from
// them, fresh and after the particles moved (lists kept or re-queried from the old tree), on
// random point sets in 1, 2 and 3 dimensions with variable h. Also the box's minimum-image
// displacement (bitwise antisymmetric) and wrap.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "core/spatial_sort.hpp"
#include "kernels/gaussian.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/kdtree.hpp"
#include "neighbours/neighbour_lists.hpp"

using namespace rsph;

namespace {

template <int D>
Box<D> make_box(std::uint32_t periodic_mask) {
    Box<D> box;
    for (int k = 0; k < D; ++k) {
        box.lo[k] = -0.5 + 0.25 * k;       // not at the origin
        box.hi[k] = box.lo[k] + 1.0 + 0.2 * k;  // not a cube
        box.periodic[k] = (periodic_mask >> k) & 1u;
    }
    return box;
}

// n random points in the box, h in [h0, 4 h0] (some exactly h0, to exercise the owner tie-break),
// ids 0..n-1 in shuffled order, a fraction of boundary particles.
template <int D>
Particles<D> random_particles(const Box<D>& box, std::size_t n, double h0, double boundary_fraction,
                              std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<std::uint64_t> ids(n);
    std::iota(ids.begin(), ids.end(), std::uint64_t{0});
    std::shuffle(ids.begin(), ids.end(), rng);
    Particles<D> p;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x;
        for (int k = 0; k < D; ++k) x[k] = box.lo[k] + u01(rng) * (box.hi[k] - box.lo[k]);
        const double h = u01(rng) < 0.2 ? h0 : h0 * (1.0 + 3.0 * u01(rng));
        const auto kind = u01(rng) < boundary_fraction ? ParticleKind::boundary : ParticleKind::fluid;
        p.append(x, Vec<D>::Zero(), 1.0, 1.0, 1.0, 1.0, h, ids[i], kind);
    }
    return p;
}

// h0 = fraction * mean spacing; the largest query radius (3 * 4 h0 * 1.2) must stay below half
// the shortest periodic length.
template <int D>
double pick_h0(std::size_t n, double fraction) {
    const double dx = 1.0 / std::pow(static_cast<double>(n), 1.0 / D);
    const double h0 = fraction * dx;
    REQUIRE(3.0 * 4.0 * h0 * 1.2 < 0.5);
    return h0;
}

template <int D>
std::vector<std::uint32_t> brute_radius(const Box<D>& box, const std::vector<Vec<D>>& x, const Vec<D>& q,
                                        double radius) {
    std::vector<std::uint32_t> out;
    for (std::size_t j = 0; j < x.size(); ++j)
        if (box.displacement(q, x[j]).norm() < radius) out.push_back(static_cast<std::uint32_t>(j));
    return out;
}

template <int D>
void check_radius_query(std::uint32_t periodic_mask, std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const Box<D> box = make_box<D>(periodic_mask);
    const double h0 = pick_h0<D>(n, 0.5);
    const auto parts = random_particles<D>(box, n, h0, 0.0, rng);
    KdTree<D> tree;
    tree.build(parts.x, box);
    REQUIRE(tree.size() == n);

    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<std::uint32_t> got;
    std::size_t total = 0, mismatches = 0;
    // queries at particles and at random points; the radius spans the whole candidate range
    const std::size_t nq = 400;
    for (std::size_t s = 0; s < nq; ++s) {
        Vec<D> q;
        if (s % 2 == 0) {
            q = parts.x[(s * 7919) % n];
        } else {
            for (int k = 0; k < D; ++k) q[k] = box.lo[k] + u01(rng) * (box.hi[k] - box.lo[k]);
        }
        // every 10th query sits right at a face, where the periodic images matter most
        if (s % 10 == 3) q[0] = box.lo[0];
        if (s % 10 == 7) q[D - 1] = std::nextafter(box.hi[D - 1], box.lo[D - 1]);
        const double radius = 3.0 * h0 * (1.0 + 3.0 * u01(rng)) * 1.2;
        tree.radius_query(q, radius, got);
        std::sort(got.begin(), got.end());  // tree order, or sorted where images were searched
        const auto want = brute_radius(box, parts.x, q, radius);
        total += want.size();
        if (got != want) ++mismatches;
    }
    CHECK(mismatches == 0);
    CHECK(total > nq);  // the queries found something
}

// All unordered pairs within 3 max(h_a, h_b), not both boundary, encoded (min index, max index)
// as one sorted 64-bit key.
std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

template <int D>
std::vector<std::uint64_t> brute_pairs(const Box<D>& box, const Particles<D>& p) {
    std::vector<std::uint64_t> out;
    const std::size_t n = p.size();
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b) {
            if (p.kind[a] == ParticleKind::boundary && p.kind[b] == ParticleKind::boundary) continue;
            const double r = box.displacement(p.x[a], p.x[b]).norm();
            if (r < 3.0 * std::max(p.h[a], p.h[b]))
                out.push_back(pair_key(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)));
        }
    return out;  // ascending by construction
}

// sorted: particles in Morton order, so that the candidate query takes its per-group path;
// unsorted, the groups are not compact and it queries particle by particle.
template <int D>
void check_pair_list(std::uint32_t periodic_mask, std::size_t n, std::uint64_t seed, bool sorted) {
    std::mt19937_64 rng(seed);
    const Box<D> box = make_box<D>(periodic_mask);
    const double h0 = pick_h0<D>(n, D == 3 ? 0.35 : 0.5);  // 3D: ~80 neighbours, not ~160
    auto parts = random_particles<D>(box, n, h0, 0.15, rng);
    if (sorted) spatial_sort(parts, 3.0 * h0);
    const auto want = brute_pairs(box, parts);
    REQUIRE(want.size() > n);

    KdTree<D> tree;
    tree.build(parts.x, box);
    for (double margin : {1.0, 1.2}) {
        CAPTURE(margin);
        tree.build(parts.x, box);
        NeighbourCandidates cand;
        query_candidates<D, GaussianKernel<D>>(tree, parts, margin, cand);
        REQUIRE(cand.list.size() == n);
        REQUIRE(cand.radius.size() == n);
        std::size_t bad_lists = 0, unsorted = 0, wrong_sets = 0;
        for (std::size_t i = 0; i < n; ++i) {
            CHECK(cand.radius[i] == GaussianKernel<D>::support(parts.h[i]) * margin);
            const auto& l = cand.list[i];
            if (!std::is_sorted(l.begin(), l.end())) ++unsorted;
            if (std::adjacent_find(l.begin(), l.end()) != l.end() || !std::binary_search(l.begin(), l.end(), i))
                ++bad_lists;
            if (l != brute_radius(box, parts.x, parts.x[i], cand.radius[i])) ++wrong_sets;
        }
        CHECK(bad_lists == 0);
        CHECK(unsorted == 0);
        CHECK(wrong_sets == 0);

        // Every pair is found from both sides, once, never with itself, never two boundary
        // particles: the set of (min, max) keys over all partners is the brute-force set, each
        // key exactly twice.
        auto check_partners = [&](const Particles<D>& ps, const std::vector<std::uint64_t>& expect) {
            const NeighbourStats st = find_interactions<D, GaussianKernel<D>>(ps, box, cand);
            std::vector<std::uint64_t> got;
            std::size_t self_entries = 0, boundary_pairs = 0, unsorted_lists = 0;
            for (std::size_t i = 0; i < ps.size(); ++i) {
                if (!std::is_sorted(cand.list[i].begin(), cand.list[i].end())) ++unsorted_lists;
                for_each_partner<D, GaussianKernel<D>>(ps, box, cand.list[i], i, [&](std::uint32_t j, const Vec<D>&, double) {
                    if (j == i) ++self_entries;
                    if (ps.kind[i] == ParticleKind::boundary && ps.kind[j] == ParticleKind::boundary) ++boundary_pairs;
                    got.push_back(pair_key(static_cast<std::uint32_t>(i), j));
                });
            }
            CHECK(st.interactions == got.size());
            std::sort(got.begin(), got.end());
            CHECK(self_entries == 0);
            CHECK(boundary_pairs == 0);
            CHECK(unsorted_lists == 0);
            std::vector<std::uint64_t> twice;
            for (auto k : expect) twice.insert(twice.end(), {k, k});
            CHECK(got == twice);
            return st;
        };
        const NeighbourStats st = check_partners(parts, want);

        // The lists kept over steps: most particles move a little, every third one fast (some
        // across periodic faces), and 2 % more are appended each step (as inlets and outlets do).
        // After each step the lists are extended to the new particles, the tree indexes them at
        // their present positions, the fast and the new ones are re-queried and inserted into the
        // slow lists (refresh_fast, the neighbour stage on kept lists), particles whose lists no
        // longer guarantee their support are re-queried from the tree of the old positions (as
        // the density stage does), and the partners still equal brute force.
        auto moved = parts;
        std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
        std::size_t requeried = 0, fast = 0, inserted = 0;
        for (int s = 0; s < 3; ++s) {
            CAPTURE(s);
            for (std::size_t i = 0; i < moved.size(); ++i) {
                const double step = (i % 3 == 0 ? 0.3 : 0.01) * h0;
                Vec<D> d;
                for (int k = 0; k < D; ++k) d[k] = u(rng);
                d *= step / std::sqrt(static_cast<double>(D));
                moved.x[i] = box.wrap(moved.x[i] + d);
                cand.moved[i] += d.norm();
            }
            const std::uint64_t generation = moved.generation;
            for (std::size_t k = 0; k < n / 50; ++k) {
                Vec<D> x;
                for (int j = 0; j < D; ++j) x[j] = box.lo[j] + u01(rng) * (box.hi[j] - box.lo[j]);
                moved.append(x, Vec<D>::Zero(), 1.0, 1.0, 1.0, 1.0, h0 * (1.0 + 3.0 * u01(rng)), n + moved.size(),
                             u01(rng) < 0.15 ? ParticleKind::boundary : ParticleKind::fluid);
            }
            CHECK(moved.generation == generation);  // appending keeps the indices
            cand.extend(moved.size());
            tree.extend(moved.x);
            CHECK(tree.size() == moved.size());
            const MotionSinceBuild motion = motion_since_build(cand);
            CHECK(motion.fast >= moved.size() - n);  // the appended ones are fast
            refresh_fast<D, GaussianKernel<D>>(tree, moved, margin, motion, cand);
            fast = cand.fast - (moved.size() - n);
            inserted += cand.fast_inserted;
            for (std::size_t i = 0; i < moved.size(); ++i)
                if (GaussianKernel<D>::support(moved.h[i]) > cand.guaranteed(i)) {
                    requery(tree, moved.x, i, GaussianKernel<D>::support(moved.h[i]) * margin, cand);
                    ++requeried;
                }
            check_partners(moved, brute_pairs(box, moved));
        }
        if (margin == 1.0) CHECK(fast == n);  // no skin: every particle that moved is fast
        if (margin == 1.2) {                    // the skin covers the slow ones' motion
            CHECK(fast > 0);
            CHECK(fast <= n / 3 + 1);
            CHECK(inserted > 0);  // fast particles reached slow ones that did not list them
            CHECK(requeried == 0);
        }
        tree.build(parts.x, box);
        if (margin == 1.0) CHECK(st.extras > 0);  // variable h: some partners only reach from their side
    }
}

}  // namespace

TEST_CASE("neighbours: kd-tree radius query equals brute force") {
    for (std::uint32_t mask : {0u, 1u}) {
        CAPTURE(mask);
        check_radius_query<1>(mask, 3000, 11 + mask);
    }
    for (std::uint32_t mask : {0u, 1u, 3u}) {
        CAPTURE(mask);
        check_radius_query<2>(mask, 3000, 21 + mask);
    }
    for (std::uint32_t mask : {0u, 5u, 7u}) {
        CAPTURE(mask);
        check_radius_query<3>(mask, 4000, 31 + mask);
    }
}

TEST_CASE("neighbours: partners equal brute force, each pair found from both sides once") {
    for (bool sorted : {false, true}) {
        CAPTURE(sorted);
        for (std::uint32_t mask : {0u, 1u}) {
            CAPTURE(mask);
            check_pair_list<1>(mask, 3000, 41 + mask, sorted);
        }
        for (std::uint32_t mask : {0u, 3u}) {
            CAPTURE(mask);
            check_pair_list<2>(mask, 2500, 51 + mask, sorted);
        }
        for (std::uint32_t mask : {0u, 2u, 7u}) {
            CAPTURE(mask);
            check_pair_list<3>(mask, 3000, 61 + mask, sorted);
        }
    }
}

TEST_CASE("neighbours: empty and single-particle sets") {
    const Box<2> box = make_box<2>(3u);
    Particles<2> parts;
    KdTree<2> tree;
    tree.build(parts.x, box);
    NeighbourCandidates cand;
    query_candidates<2, GaussianKernel<2>>(tree, parts, 1.2, cand);
    CHECK(find_interactions<2, GaussianKernel<2>>(parts, box, cand).interactions == 0);

    parts.append(Vec<2>(0.1, 0.9), Vec<2>::Zero(), 1.0, 1.0, 1.0, 1.0, 0.05, 0, ParticleKind::fluid);
    tree.build(parts.x, box);
    query_candidates<2, GaussianKernel<2>>(tree, parts, 1.2, cand);
    REQUIRE(cand.list.size() == 1);
    CHECK(cand.list[0] == std::vector<std::uint32_t>{0});  // itself, once, despite the periodic images
    CHECK(find_interactions<2, GaussianKernel<2>>(parts, box, cand).interactions == 0);
}

TEST_CASE("box: minimum-image displacement is bitwise antisymmetric") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const Box<3> box = make_box<3>(7u);
    const Box<3> mixed = make_box<3>(5u);
    std::size_t asym = 0, too_long = 0;
    for (int s = 0; s < 20000; ++s) {
        Vec<3> a, b;
        for (int k = 0; k < 3; ++k) {
            const double L = box.hi[k] - box.lo[k];
            a[k] = box.lo[k] + u01(rng) * L;
            b[k] = box.lo[k] + u01(rng) * L;
        }
        for (const Box<3>* bx : {&box, &mixed}) {
            const Vec<3> dab = bx->displacement(a, b), dba = bx->displacement(b, a);
            for (int k = 0; k < 3; ++k) {
                if (std::bit_cast<std::uint64_t>(dab[k]) != std::bit_cast<std::uint64_t>(-dba[k])) ++asym;
                const double L = bx->hi[k] - bx->lo[k];
                if (bx->periodic[k] ? std::abs(dab[k]) > 0.5 * L : dab[k] != a[k] - b[k]) ++too_long;
            }
        }
    }
    CHECK(asym == 0);
    CHECK(too_long == 0);
}

TEST_CASE("box: wrap puts points into [lo, hi) on periodic axes") {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    const Box<3> box = make_box<3>(3u);  // axis 2 not periodic
    std::size_t outside = 0, moved_wrongly = 0, changed_fixed_axis = 0;
    auto check_one = [&](const Vec<3>& x) {
        const Vec<3> w = box.wrap(x);
        for (int k = 0; k < 3; ++k) {
            if (!box.periodic[k]) {
                if (w[k] != x[k]) ++changed_fixed_axis;
                continue;
            }
            if (!(w[k] >= box.lo[k] && w[k] < box.hi[k])) ++outside;
            const double L = box.hi[k] - box.lo[k];
            const double shifts = (w[k] - x[k]) / L;  // a whole number of periods
            if (std::abs(shifts - std::round(shifts)) > 1e-9) ++moved_wrongly;
        }
    };
    for (int s = 0; s < 20000; ++s) check_one(Vec<3>(u(rng), u(rng), u(rng)));
    // edges: exactly lo and hi, just below lo (floor rounds the shifted value up to hi)
    for (int k = 0; k < 2; ++k) {
        for (double x : {box.lo[k], box.hi[k], std::nextafter(box.lo[k], -10.0), std::nextafter(box.hi[k], 10.0),
                         std::nextafter(box.hi[k], -10.0), box.lo[k] - 1e-17, box.hi[k] + 3.0 * (box.hi[k] - box.lo[k])}) {
            Vec<3> p(0.1, 0.3, 0.7);
            p[k] = x;
            check_one(p);
        }
    }
    CHECK(outside == 0);
    CHECK(moved_wrongly == 0);
    CHECK(changed_fixed_axis == 0);
    // points inside stay bitwise where they are
    const Vec<3> inside(0.0, 0.5, 0.9);
    CHECK(box.wrap(inside) == inside);
}
