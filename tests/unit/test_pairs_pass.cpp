// The pairs stage on the packed records (stages/pairs_pass.hpp) gives bitwise the signal speeds,
// the completed lists and the counts of the one-loop pass (find_interactions() with
// SignalSpeedVisitor on the particle arrays), in 1, 2 and 3D, with and without periodic axes, with
// smoothing lengths over a factor 4 (many extras), approaching and receding pairs, and prescribed
// particles (no pair of two of them).
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "core/spatial_sort.hpp"
#include "kernels/gaussian.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/kdtree.hpp"
#include "neighbours/neighbour_lists.hpp"
#include "schemes/scheme_config.hpp"
#include "stages/pairs_pass.hpp"
#include "stages/partner_state.hpp"
#include "stages/timestep.hpp"

using namespace rsph;

namespace {

template <int D>
void check_pairs_pass(bool periodic, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    Box<D> box;
    for (int k = 0; k < D; ++k) {
        box.lo[k] = -0.3 * k;
        box.hi[k] = box.lo[k] + 1.0 + 0.1 * k;
        box.periodic[k] = periodic;
    }
    const std::size_t n = D == 1 ? 400 : D == 2 ? 1500 : 3000;
    const double dx = 1.0 / std::pow(static_cast<double>(n), 1.0 / D);
    Particles<D> parts;
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int k = 0; k < D; ++k) {
            x[k] = box.lo[k] + u01(rng) * (box.hi[k] - box.lo[k]);
            v[k] = 2.0 * u01(rng) - 1.0;
        }
        const double h = 0.35 * dx * (1.0 + 3.0 * u01(rng));
        const auto kind = u01(rng) < 0.15 ? ParticleKind::outlet : ParticleKind::fluid;
        const double rho = 0.5 + u01(rng), p = 0.2 + u01(rng);
        const std::size_t a = parts.append(x, v, 1.0, rho, p, 1.0, h, 1000 + i, kind);
        parts.c[a] = std::sqrt(1.4 * p / rho);
    }
    spatial_sort(parts, 3.0 * 0.35 * dx);
    KdTree<D> tree;
    tree.build(parts.x, box);
    NeighbourCandidates cand;
    query_candidates<D, GaussianKernel<D>>(tree, parts, 1.0, cand);  // no margin: lists cover support(h_a) only
    NeighbourCandidates cand_packed = cand;

    std::vector<double> vsig_arrays, vsig_packed;
    reset_signal_speeds(parts, vsig_arrays);
    const NeighbourStats want =
        find_interactions<D, GaussianKernel<D>>(parts, box, cand, SignalSpeedVisitor<D>{ArrayPartners<D>{parts}, vsig_arrays});
    SchemeConfig cfg = scheme_from_params(shared_params());
    cfg.gradient_scale = 1.0;
    std::vector<PartnerState<D>> records;
    pack_partner_states<D, GaussianKernel<D>>(parts, cfg, records);
    const NeighbourStats got =
        signal_speeds_and_extras<D, GaussianKernel<D>>(parts, records.data(), box, cand_packed, vsig_packed);

    CHECK(want.extras > n / 20);  // the extras are exercised
    CHECK(got.extras == want.extras);
    CHECK(got.interactions == want.interactions);
    std::size_t list_mismatches = 0, vsig_mismatches = 0, raised = 0;
    for (std::size_t i = 0; i < n; ++i) {
        list_mismatches += cand_packed.list[i] != cand.list[i];
        vsig_mismatches += !(vsig_packed[i] == vsig_arrays[i]);
        raised += vsig_arrays[i] > 2.0 * parts.c[i];
    }
    CHECK(list_mismatches == 0);
    CHECK(vsig_mismatches == 0);
    CHECK(raised > n / 2);  // the pairs set most signal speeds
}

}  // namespace

TEST_CASE("pairs pass on packed records: bitwise the one-loop pass, 1D") {
    check_pairs_pass<1>(false, 11);
    check_pairs_pass<1>(true, 12);
}
TEST_CASE("pairs pass on packed records: bitwise the one-loop pass, 2D") {
    check_pairs_pass<2>(false, 21);
    check_pairs_pass<2>(true, 22);
}
TEST_CASE("pairs pass on packed records: bitwise the one-loop pass, 3D") {
    check_pairs_pass<3>(false, 31);
    check_pairs_pass<3>(true, 32);
}
