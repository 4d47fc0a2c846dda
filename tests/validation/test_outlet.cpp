// Pressure outlets (boundary/outlet_buffer.hpp), in 2D: a uniform flow through a channel whose
// two ends are outlets stays uniform (the buffer lets gas out at one end and in at the other
// at the ambient pressure, neither holding it back nor drawing it out); gas at rest stays at rest;
// sound comes back with the opposite sign, as from an open pipe end; gas below or above the
// ambient pressure returns toward it; ghosts frozen at the ambient state at rest, with the fluid
// that leaves removed (the scheme before the buffer), close the channel.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "outlet_channel.hpp"

using rsph::test::ChannelRun;
using rsph::test::run_channel;
using rsph::test::ny;

TEST_CASE("outlets: a uniform flow through a channel with outlets at both ends stays uniform") {
    using Case = std::pair<std::string, rsph::SchemeKind>;
    for (const auto& [name, kind] : {Case{"rsph", rsph::SchemeKind::rsph}, Case{"gsph", rsph::SchemeKind::gsph},
                                     Case{"sph", rsph::SchemeKind::sph}}) {
        for (const double U : {0.2, -0.2}) {  // Mach 0.17, either way
            CAPTURE(name);
            CAPTURE(U);
            const ChannelRun r = run_channel(kind, U, 40.0, true);  // the gas moves 8 spacings
            MESSAGE(name << " U = " << U << ": max |v - U| " << r.max_dv << ", max |p - 1| " << r.max_dp << ", mass "
                         << r.mass / r.mass0 - 1.0 << " relative, " << r.left << " out, " << r.entered << " in, "
                         << r.steps << " steps");
            // a translation of the whole lattice, ghosts included: uniform to round-off (measured
            // 1e-13 to 1.6e-12); frozen ghosts: |v - U| 0.39, |p - 1| 0.055 (below)
            CHECK(r.max_dv < 1e-10);
            CHECK(r.max_dp < 1e-10);
            CHECK(std::abs(r.mass / r.mass0 - 1.0) < 1e-12);
            CHECK(r.left >= 7 * ny);
            CHECK(r.entered >= 7 * ny);
        }
    }
}

TEST_CASE("outlets: gas at rest stays at rest") {
    const ChannelRun r = run_channel(rsph::SchemeKind::rsph, 0.0, 10.0, true);
    MESSAGE("at rest: max |v| " << r.max_dv << ", max |p - 1| " << r.max_dp);
    CHECK(r.max_dv < 1e-12);
    CHECK(r.max_dp < 1e-12);
    CHECK(r.left == 0);
    CHECK(r.entered == 0);
}

TEST_CASE("outlets: frozen ghosts at the ambient state at rest hold the flow back") {
    const ChannelRun r = run_channel(rsph::SchemeKind::rsph, 0.2, 40.0, false);
    MESSAGE("frozen ghosts: max |v - U| " << r.max_dv << ", max |p - 1| " << r.max_dp << ", mass "
                                          << r.mass / r.mass0 - 1.0 << " relative, " << r.left << " out");
    CHECK(r.max_dv > 0.1 * 0.2);
    CHECK(r.left == 0);  // nothing gets out: the frozen ghosts close the channel
}

TEST_CASE("outlets: like an open pipe end, an outlet reflects sound with the opposite sign") {
    // a bump of 2 % splits into two pulses of 1 % that reach the ends at t ~ 20; at t = 30 their
    // reflections are 4 to 14 spacings from the ends, clear of what the bump leaves at the middle.
    // A pressure outlet fixes p, so a compression comes back as a rarefaction (an ideal open end:
    // all of it); frozen ghosts would send it back as a compression.
    using Case = std::pair<std::string, rsph::SchemeKind>;
    for (const auto& [name, kind] : {Case{"rsph", rsph::SchemeKind::rsph}, Case{"gsph", rsph::SchemeKind::gsph},
                                     Case{"sph", rsph::SchemeKind::sph}}) {
        CAPTURE(name);
        const ChannelRun r = run_channel(kind, 0.0, 30.0, true, 0.02);
        MESSAGE(name << ": reflected pulse " << r.dp_near << " of an incident 0.01");
        CHECK(r.dp_near < -0.3 * 0.01);
        CHECK(r.dp_near > -1.0 * 0.01);
    }
    const ChannelRun frozen = run_channel(rsph::SchemeKind::rsph, 0.0, 30.0, false, 0.02);
    MESSAGE("frozen ghosts: reflected pulse " << frozen.dp_near);
    CHECK(frozen.dp_near > 0.3 * 0.01);
}

// The outlet is where the gas meets the ambient pressure: gas in the channel below p_a must draw
// ambient gas in and gas above it must flow out, both back toward p_a. Ghosts that take the gas's
// internal energy instead of its density do the opposite: their density p_a / ((gamma - 1) e) is
// above that of gas expanded below p_a, so they push less than it (boundary/outlet_buffer.hpp).
// Measured with such ghosts at t = 100, from 0.9 / 1.1:
// SPH 0.107 (mass 0.18 of the start: the channel drained) / 1.267; RSPH 0.962 / 1.039; GSPH
// 0.942 / 1.024. With the gas's density: SPH 0.941 / 1.047, RSPH 0.947 / 1.020, GSPH 0.952 /
// 1.014, and the mass goes the way it should: up by two columns (32 particles) from 0.9, down
// by two from 1.1. So this catches SPH's failure; RSPH and GSPH, where such ghosts' error is
// about half as strong (p* (1/rho_a^2 + 1/rho_b^2)), still pass it by t = 100; their failure
// shows in 3D (the free jet: docs/validation/free_jet.md).
TEST_CASE("outlets: gas below or above the ambient pressure returns toward it") {
    using Case = std::pair<std::string, rsph::SchemeKind>;
    for (const auto& [name, kind] : {Case{"rsph", rsph::SchemeKind::rsph}, Case{"gsph", rsph::SchemeKind::gsph},
                                     Case{"sph", rsph::SchemeKind::sph}}) {
        for (const double p0 : {0.9, 1.1}) {
            CAPTURE(name);
            CAPTURE(p0);
            const ChannelRun r = run_channel(kind, 0.0, 100.0, true, 0.0, 0.0, p0);
            MESSAGE(name << " from p = " << p0 << ": mean p " << r.mean_p << ", mass " << r.mass / r.mass0
                         << " of the start, " << r.left << " out, " << r.entered << " in");
            CHECK(std::abs(r.mean_p - 1.0) < 0.07);
            if (p0 < 1.0) CHECK(r.mass > r.mass0);
            else CHECK(r.mass < r.mass0);
        }
    }
}

// Gas that crosses an outlet face back and forth must not leave a new ghost at the same far
// point on every return: those ghosts would coincide, move as one and enter as a clump of
// coincident gas (the default free jet's GSPH run blew up so at t = 2.71 s). The first return
// refills the column a buffer depth out; later returns find that ghost there and add none.
TEST_CASE("outlets: gas crossing a face back and forth adds one ghost, not one per crossing") {
    rsph::OutletBuffer<2> out;
    out.box.lo = rsph::Vec<2>(0.0, 0.0);
    out.box.hi = rsph::Vec<2>(10.0, 10.0);
    out.open[0][1] = true;  // the face x = 10 is an outlet
    out.spacing = 1.0;
    out.layers = 4;
    out.ambient_pressure = [](const rsph::Vec<2>&) { return 1.0; };
    out.ambient_mass = [](const rsph::Vec<2>&) { return 1.0; };
    rsph::Particles<2> p;
    std::uint64_t next_id = 1;
    const auto gas = p.append(rsph::Vec<2>(9.99, 5.5), rsph::Vec<2>(1.0, 0.0), 1.0, 1.0, 1.0, 2.5, 1.2, next_id++,
                              rsph::ParticleKind::fluid);
    auto ghosts = [&] {
        std::size_t k = 0;
        for (std::size_t i = 0; i < p.size(); ++i) k += p.kind[i] == rsph::ParticleKind::outlet;
        return k;
    };
    std::uint64_t entered = 0, not_refilled = 0;
    for (int crossing = 0; crossing < 10; ++crossing) {
        p.x[gas][0] = 10.01 + 0.001 * crossing;  // out: a ghost where it is
        auto c = out.exchange(p, next_id);
        CHECK(p.kind[gas] == rsph::ParticleKind::outlet);
        CHECK(c.left == 1);
        p.x[gas][0] = 9.99 - 0.001 * crossing;  // back in: gas again
        c = out.exchange(p, next_id);
        CHECK(p.kind[gas] == rsph::ParticleKind::fluid);
        entered += c.entered;
        not_refilled += c.not_refilled;
    }
    CHECK(entered == 10);
    CHECK(not_refilled == 9);
    REQUIRE(ghosts() == 1);  // the one refill, a buffer depth beyond the first return
    CHECK(p.x[p.size() - 1][0] == doctest::Approx(13.99));
    CHECK(p.x[p.size() - 1][1] == 5.5);
    // A ghost that enters where the column beyond it is a lattice (the next ghost a spacing out)
    // is refilled as before.
    const auto g = p.append(rsph::Vec<2>(9.995, 2.5), rsph::Vec<2>(-1.0, 0.0), 1.0, 1.0, 1.0, 2.5, 1.2, next_id++,
                            rsph::ParticleKind::outlet);
    for (int layer = 1; layer < out.layers; ++layer)
        p.append(rsph::Vec<2>(9.995 + layer, 2.5), rsph::Vec<2>(-1.0, 0.0), 1.0, 1.0, 1.0, 2.5, 1.2, next_id++,
                 rsph::ParticleKind::outlet);
    const auto c = out.exchange(p, next_id);
    CHECK(p.kind[g] == rsph::ParticleKind::fluid);
    CHECK(c.entered == 1);
    CHECK(c.not_refilled == 0);
    CHECK(p.x[p.size() - 1][0] == doctest::Approx(13.995));
}
