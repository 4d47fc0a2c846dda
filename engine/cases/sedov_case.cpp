// The Sedov-Taylor blast wave in 3D: gas at rest (rho = 1, P = 1e-5, gamma = 5/3) in the periodic
// box [-0.5, 0.5]^3, and the energy E given, as internal energy in equal parts per unit mass, to
// the particles within 2 lattice spacings of the centre (33 particles). The similarity solution
// has its shock at R = xi_0 (E t^2 / rho)^(1/5), xi_0 = 1.1517 for gamma = 5/3, with the density
// jump (gamma + 1)/(gamma - 1) = 4 of a strong shock; at t = 0.05 and E = 1, R = 0.348.
// cases/sedov.py compares the radial profiles with the exact solution.
#include <cmath>

#include "cases/lattice_case.hpp"

namespace rsph {

namespace {

const io::Schema& sedov_schema() {
    static const io::Schema schema = lattice_schema(
        "sedov", "32", "0.05", "final time", {io::key("energy", io::KeyType::real, "1", "blast energy E").greater_than(0.0)});
    return schema;
}

constexpr double sedov_p0 = 1e-5;

LatticeProblem<3> sedov_problem(const io::Params& p) {
    LatticeProblem<3> pr;
    pr.name = "sedov";
    pr.box.lo = Vec<3>::Constant(-0.5);
    pr.box.hi = Vec<3>::Constant(0.5);
    pr.box.periodic = {true, true, true};
    pr.cells = p.integer("n");
    pr.state = [](const Vec<3>&) {
        LatticeState s;
        s.rho = 1.0;
        s.p = sedov_p0;
        return s;
    };
    const double energy = p.real("energy"), gamma = p.real("gamma");
    const double r_dep = 2.0 / static_cast<double>(pr.cells);
    pr.adjust = [energy, gamma, r_dep](Particles<3>& parts) {
        double mass = 0.0;  // summed in index order
        for (std::size_t i = 0; i < parts.size(); ++i)
            if (parts.x[i].norm() < r_dep) mass += parts.m[i];
        const IdealGas eos{gamma};
        for (std::size_t i = 0; i < parts.size(); ++i) {
            if (!(parts.x[i].norm() < r_dep)) continue;
            parts.e[i] += energy / mass;
            parts.p[i] = eos.pressure(parts.rho[i], parts.e[i]);
            parts.c[i] = eos.sound_speed(parts.rho[i], parts.p[i]);
        }
    };
    return pr;
}

}  // namespace

CaseEntry sedov_case() {
    return {"sedov", "3D Sedov-Taylor blast: shock radius and peak density against the similarity solution (cases/sedov.py)",
            &sedov_schema,
            [](const io::Params& p) {
                // the hot centre sets the first step: e = E / (33 m) there
                const double n = static_cast<double>(p.integer("n"));
                const double e = p.real("energy") / (33.0 / (n * n * n));
                const double c = std::sqrt(p.real("gamma") * (p.real("gamma") - 1.0) * e);
                return lattice_estimate(p, 3, 1.0, c, 0.0);
            },
            [](const io::Params& p, const RunOptions& opt) { return run_lattice(sedov_problem(p), sedov_schema(), p, opt); },
            {}};
}

}  // namespace rsph
