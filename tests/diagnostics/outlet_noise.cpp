// Not part of the suite: a diagnostic of a defect of the pressure outlets (README, Open points).
// The 2D channel of the outlet tests (tests/validation/outlet_channel.hpp) with gas at rest plus
// a random velocity of +-NOISE per component: the fluid mass, mean pressure and rms velocity at
// T_END, for RSPH, GSPH and SPH. With outlets (OUTLETS = 1, the default) SPH's channel drains
// (2026-12-17: mass 0.936 at t = 200, 0.309 at t = 400); with frozen ghosts (OUTLETS = 0) the
// noise decays for every scheme and the mass stays. Build and run from the repository root, after
// `bash tests/setup.sh` (about a minute for 0.05 400 1):
//   c++ -std=c++20 -O2 -DNDEBUG -DEIGEN_NO_DEBUG -ffp-contract=off -fno-math-errno -fno-trapping-math -Iengine -isystem /usr/include/eigen3 -isystem /usr/include/hdf5/serial tests/diagnostics/outlet_noise.cpp build/engine/librsph_engine.a -ltbb -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -o /tmp/outlet_noise
//   /tmp/outlet_noise NOISE T_END OUTLETS
// Once the outlets are fixed this belongs in test_outlet.cpp as a test.
#include <cstdio>
#include <cstdlib>

#include "../validation/outlet_channel.hpp"

int main(int argc, char** argv) {
    const double noise = argc > 1 ? std::atof(argv[1]) : 0.05;
    const double t_end = argc > 2 ? std::atof(argv[2]) : 200.0;
    const bool outlets = argc > 3 ? std::atoi(argv[3]) != 0 : true;
    const char* names[] = {"rsph", "gsph", "sph"};
    const rsph::SchemeKind kinds[] = {rsph::SchemeKind::rsph, rsph::SchemeKind::gsph, rsph::SchemeKind::sph};
    for (int k = 0; k < 3; ++k) {
        const rsph::test::ChannelRun r = rsph::test::run_channel(kinds[k], 0.0, t_end, outlets, 0.0, noise);
        std::printf("%s: t = %g, mass %.5f of the start, mean p %.5f, rms v %.4f, %llu out, %llu in, %zu steps\n",
                    names[k], t_end, r.mass / r.mass0, r.mean_p, r.rms_v, static_cast<unsigned long long>(r.left),
                    static_cast<unsigned long long>(r.entered), r.steps);
    }
}
