// The Gresho-Chan vortex (Gresho & Chan 1990; as in Springel 2010, MNRAS 401, 791, Sec. 8.4): a
// steady 2D vortex in the periodic unit square, rho = 1, gamma = 5/3, about the centre (0.5, 0.5)
//   v_phi = 5r (r < 0.2), 2 - 5r (0.2 <= r < 0.4), 0 beyond;
//   P = 5 + 12.5 r^2, 9 + 12.5 r^2 - 20 r + 4 ln(5r), 3 + 4 ln 2,
// the pressure gradient balancing the centrifugal force exactly; any motion away from it is the
// scheme's error (cases/gresho.py measures L1(v_phi) and the kinetic-energy loss).
#include <cmath>
#include <tuple>

#include "cases/lattice_case.hpp"

namespace rsph {

namespace {

const io::Schema& gresho_schema() {
    static const io::Schema schema = lattice_schema("gresho", "64", "1", "final time");
    return schema;
}

LatticeState gresho_state(const Vec<2>& x) {
    const double dx = x[0] - 0.5, dy = x[1] - 0.5, r = std::sqrt(dx * dx + dy * dy);
    double vphi = 0.0, p = 3.0 + 4.0 * std::log(2.0);
    if (r < 0.2) {
        vphi = 5.0 * r;
        p = 5.0 + 12.5 * r * r;
    } else if (r < 0.4) {
        vphi = 2.0 - 5.0 * r;
        p = 9.0 + 12.5 * r * r - 20.0 * r + 4.0 * std::log(5.0 * r);
    }
    LatticeState s;
    s.rho = 1.0;
    s.p = p;
    if (r > 0.0) s.v = {-vphi * dy / r, vphi * dx / r, 0.0};
    return s;
}

LatticeProblem<2> gresho_problem(const io::Params& p) {
    LatticeProblem<2> pr;
    pr.name = "gresho";
    pr.box.periodic = {true, true};
    pr.cells = p.integer("n");
    pr.state = gresho_state;
    const IdealGas eos{p.real("gamma")};
    pr.errors = [eos](const Particles<2>& parts, double) {  // steady: the initial state is exact
        return l1_errors(parts, [&](const Vec<2>& x) {
            const LatticeState s = gresho_state(x);
            return std::tuple{s.rho, Vec<2>(s.v[0], s.v[1]), s.p, eos.internal_energy(s.rho, s.p)};
        }, [](const Vec<2>&) { return true; });
    };
    return pr;
}

}  // namespace

CaseEntry gresho_case() {
    return {"gresho", "2D Gresho-Chan vortex, a steady state: L1(v_phi) and kinetic-energy loss (cases/gresho.py)",
            &gresho_schema,
            [](const io::Params& p) { return lattice_estimate(p, 2, 1.0, std::sqrt(p.real("gamma") * (3.0 + 4.0 * std::log(2.0))), 1.0); },
            [](const io::Params& p, const RunOptions& opt) { return run_lattice(gresho_problem(p), gresho_schema(), p, opt); },
            &double_n};
}

}  // namespace rsph
