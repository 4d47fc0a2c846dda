// Linear waves in the periodic unit square (2D), at rho_0 = 1 and c_0 = 1 (P_0 = 1/gamma), the
// cleanest measure of a scheme's dissipation away from shocks (cases/linear_wave.py fits the decay
// rate Gamma of the wave's amplitude and gives the effective viscosity nu_eff = Gamma / k^2):
// - sound: a travelling wave along x, delta rho / rho_0 = A sin(k x), v_x = A c_0 sin(k x),
//   delta P = c_0^2 delta rho (adiabatic), k = 2 pi; without dissipation it travels unchanged;
// - shear: v_y = A sin(k x) at uniform density and pressure, a steady state without viscosity,
//   which a viscosity nu damps as exp(-nu k^2 t).
#include <cmath>
#include <numbers>

#include "cases/lattice_case.hpp"

namespace rsph {

namespace {

const io::Schema& wave_schema() {
    static const io::Schema schema = lattice_schema(
        "linear_wave", "64", "5", "final time (the sound wave's period is 1)",
        {io::key("mode", io::KeyType::string, "sound", "sound: travelling sound wave along x; shear: v_y = A sin(2 pi x)")
             .one_of({"sound", "shear"}),
         io::key("amplitude", io::KeyType::real, "1e-4", "A: delta rho / rho_0 of the sound wave, v_y / c_0 of the shear wave")
             .greater_than(0.0)
             .at_most(0.1)});
    return schema;
}

LatticeProblem<2> wave_problem(const io::Params& p) {
    LatticeProblem<2> pr;
    pr.name = "linear_wave";
    pr.box.periodic = {true, true};
    pr.cells = p.integer("n");
    const double gamma = p.real("gamma"), a = p.real("amplitude");
    const bool sound = p.string("mode") == "sound";
    pr.state = [gamma, a, sound](const Vec<2>& x) {
        const double s = std::sin(2.0 * std::numbers::pi * x[0]);
        LatticeState st;
        const double p0 = 1.0 / gamma;  // c_0 = 1 at rho_0 = 1
        if (sound) {
            st.rho = 1.0 + a * s;
            st.p = p0 * std::pow(st.rho, gamma);  // adiabatic: delta P = c_0^2 delta rho to first order
            st.v = {a * s, 0.0, 0.0};
        } else {
            st.rho = 1.0;
            st.p = p0;
            st.v = {0.0, a * s, 0.0};
        }
        return st;
    };
    return pr;
}

}  // namespace

CaseEntry linear_wave_case() {
    return {"linear_wave", "2D periodic sound or shear wave: decay rate and effective viscosity (cases/linear_wave.py)",
            &wave_schema, [](const io::Params& p) { return lattice_estimate(p, 2, 1.0, 1.0, p.real("amplitude")); },
            [](const io::Params& p, const RunOptions& opt) { return run_lattice(wave_problem(p), wave_schema(), p, opt); },
            {}};
}

}  // namespace rsph
