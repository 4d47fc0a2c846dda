// The free jet's measures (engine/cases/free_jet.hpp): jet-front distance (99th percentile of the
// height of inlet gas that is fluid), jet mass, and the momentum-balance head speed.
#include <doctest/doctest.h>

#include <cmath>

#include "cases/free_jet.hpp"

using rsph::ParticleKind;
using rsph::Vec;

namespace {

void add(rsph::Particles<3>& p, double z, double mass, ParticleKind kind, int origin) {
    p.append(Vec<3>(0.0, 0.0, z), Vec<3>::Zero(), mass, 1.0, 1.0, 2.5, 1.0, p.size(), kind, origin);
}

}  // namespace

TEST_CASE("jet front: the 99th percentile of the inlet gas's height, ambient and reservoir left out") {
    rsph::Particles<3> p;
    CHECK(rsph::jet_front_distance(p) == 0.0);  // before any jet gas entered
    for (int k = 100; k >= 0; --k) add(p, k, 2.0, ParticleKind::fluid, 1);  // z = 0 ... 100, unsorted
    add(p, 500.0, 7.0, ParticleKind::fluid, 0);     // ambient gas higher up
    add(p, -4.0, 3.0, ParticleKind::inlet, 1);       // reservoir below the nozzle
    add(p, 900.0, 5.0, ParticleKind::boundary, 0);  // outlet ghost
    CHECK(rsph::jet_front_distance(p) == 99.0);      // index floor(0.99 * 100) of the 101 heights
    CHECK(rsph::jet_front_distance(p, 0.5) == 50.0);
    CHECK(rsph::jet_front_distance(p, 1.0) == 100.0);
    // one particle thrown far ahead does not move the front
    add(p, 10000.0, 2.0, ParticleKind::fluid, 1);
    CHECK(rsph::jet_front_distance(p) == 99.0);  // index floor(0.99 * 101) of 0 ... 100, 10000
    CHECK(rsph::jet_mass(p) == 2.0 * 102);
}

TEST_CASE("jet front: momentum-balance head speed v_j / (1 + sqrt(rho_a / rho_j))") {
    rsph::FreeJetSetup s;
    CHECK(s.head_speed_estimate() == doctest::Approx(250.0));  // same gas: v_j / 2
    s.jet_T = s.ambient_T / 4.0;                                // jet 4x denser
    CHECK(s.jet_rho() == doctest::Approx(4.0 * s.ambient_rho()));
    CHECK(s.head_speed_estimate() == doctest::Approx(500.0 / 1.5));
    CHECK(s.ambient_rho() == doctest::Approx(101000.0 / (287.0 * 273.0)));
}
