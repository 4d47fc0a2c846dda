// Morton sort: a permutation of every array, in non-decreasing key order, the same for any input order.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "core/spatial_sort.hpp"

using namespace rsph;

TEST_CASE("spatial sort: every array permuted together into Morton order") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    Particles<3> p;
    for (std::uint64_t i = 0; i < 2000; ++i)
        p.append(Vec<3>(u(rng), u(rng), u(rng)), Vec<3>(1.0 * i, 0, 0), 1.0 + i, 1.0, 2.0, 3.0 + i, 0.5, 7000 - i,
                 i % 7 ? ParticleKind::fluid : ParticleKind::boundary);
    const Particles<3> before = p;
    spatial_sort(p, 1.5);
    REQUIRE(p.size() == before.size());
    // each particle's fields travel with it
    std::size_t mismatched = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
        const std::size_t i = 7000 - p.id[j];
        if (p.x[j] != before.x[i] || p.v[j] != before.v[i] || p.m[j] != before.m[i] || p.e[j] != before.e[i] ||
            p.kind[j] != before.kind[i])
            ++mismatched;
    }
    CHECK(mismatched == 0);
    Vec<3> lo = before.x[0];
    for (const auto& x : before.x) lo = lo.cwiseMin(x);
    bool ordered = true;
    for (std::size_t j = 1; j < p.size(); ++j) {
        const auto ka = morton_key<3>(p.x[j - 1], lo, 1.5), kb = morton_key<3>(p.x[j], lo, 1.5);
        ordered = ordered && (ka < kb || (ka == kb && p.id[j - 1] < p.id[j]));
    }
    CHECK(ordered);
    // sorting again changes nothing
    Particles<3> again = p;
    spatial_sort(again, 1.5);
    CHECK(again.id == p.id);
    CHECK(again.x == p.x);
}

TEST_CASE("spatial sort: Morton keys interleave the cell coordinates") {
    const Vec<2> lo(0.0, 0.0);
    CHECK(morton_key<2>(Vec<2>(0.5, 0.5), lo, 1.0) == 0);
    CHECK(morton_key<2>(Vec<2>(1.5, 0.5), lo, 1.0) == 1);
    CHECK(morton_key<2>(Vec<2>(0.5, 1.5), lo, 1.0) == 2);
    CHECK(morton_key<2>(Vec<2>(1.5, 1.5), lo, 1.0) == 3);
    CHECK(morton_key<3>(Vec<3>(0.5, 0.5, 1.5), Vec<3>::Zero(), 1.0) == 4);
    CHECK(morton_key<1>(Vec<1>(5.5), Vec<1>::Zero(), 1.0) == 5);
}
