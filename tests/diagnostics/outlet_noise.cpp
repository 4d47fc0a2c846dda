// Not part of the suite: a diagnostic of the pressure outlets (docs/validation/free_jet.md, "Open points"). The 2D
// channel of the outlet tests (tests/validation/outlet_channel.hpp) with gas at rest plus a
// random velocity of +-NOISE per component, starting at pressure P_FLUID (ambient 1): the fluid
// mass, mean pressure, rms and mean velocity at T_END, for RSPH, GSPH and SPH; OUTLETS = 0 puts
// frozen ghosts at the ends instead (the noise then decays for every scheme and the mass stays).
// With ghosts that take the gas's internal energy instead, SPH's channel drains (NOISE 0.05: mass
// 0.309 at t = 400); with the gas's density it keeps its mass (1.0000), and what grows is a drift through the channel (SPH mean vx +0.036 at t = 400, GSPH +0.013,
// RSPH +0.005). The test "gas below or above the ambient pressure returns toward it" of
// test_outlet.cpp is this with NOISE 0 and P_FLUID 0.9 / 1.1. Build and run from the repository
// root, after `bash tests/setup.sh` (about a minute for 0.05 400):
//   c++ -std=c++20 -O2 -DNDEBUG -DEIGEN_NO_DEBUG -ffp-contract=off -fno-math-errno -fno-trapping-math -Iengine -isystem /usr/include/eigen3 -isystem /usr/include/hdf5/serial tests/diagnostics/outlet_noise.cpp build/engine/librsph_engine.a -ltbb -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -o /tmp/outlet_noise
//   /tmp/outlet_noise NOISE T_END [OUTLETS [P_FLUID]]
#include <cstdio>
#include <cstdlib>

#include "../validation/outlet_channel.hpp"

int main(int argc, char** argv) {
    const double noise = argc > 1 ? std::atof(argv[1]) : 0.05;
    const double t_end = argc > 2 ? std::atof(argv[2]) : 200.0;
    const bool outlets = argc > 3 ? std::atoi(argv[3]) != 0 : true;
    const double p_fluid = argc > 4 ? std::atof(argv[4]) : 1.0;
    const char* names[] = {"rsph", "gsph", "sph"};
    const rsph::SchemeKind kinds[] = {rsph::SchemeKind::rsph, rsph::SchemeKind::gsph, rsph::SchemeKind::sph};
    for (int k = 0; k < 3; ++k) {
        const rsph::test::ChannelRun r = rsph::test::run_channel(kinds[k], 0.0, t_end, outlets, 0.0, noise, p_fluid);
        std::printf("%s: t = %g, mass %.5f of the start, mean p %.5f, rms v %.4f, mean vx %+.4f, %llu out, %llu in, %zu steps\n",
                    names[k], t_end, r.mass / r.mass0, r.mean_p, r.rms_v, r.mean_vx, static_cast<unsigned long long>(r.left),
                    static_cast<unsigned long long>(r.entered), r.steps);
    }
}
