// The Noh implosion in 2D (Noh 1987, J. Comput. Phys. 72, 78): cold gas (rho_0 = 1, P = 1e-6,
// gamma = 5/3) moving at unit speed toward the centre of the periodic box [-1, 1]^2. The exact
// solution has a shock at r = t/3 with rho = 16 behind it, and rho = 1 + t/r ahead of it; at
// t = 0.6 the shock is at 0.2, and the seams of the periodic box (where the inflows part) are
// far from it. cases/noh.py compares the radial profile with the exact one.
#include <cmath>
#include <tuple>

#include "cases/lattice_case.hpp"

namespace rsph {

namespace {

const io::Schema& noh_schema() {
    static const io::Schema schema = lattice_schema("noh", "128", "0.6", "final time (shock at r = t/3)");
    return schema;
}

LatticeProblem<2> noh_problem(const io::Params& p) {
    LatticeProblem<2> pr;
    pr.name = "noh";
    pr.box.lo = Vec<2>(-1.0, -1.0);
    pr.box.hi = Vec<2>(1.0, 1.0);
    pr.box.periodic = {true, true};
    pr.cells = p.integer("n");
    pr.state = [](const Vec<2>& x) {
        LatticeState s;
        s.rho = 1.0;
        s.p = 1e-6;
        const double r = x.norm();  // no particle sits at the centre (an even lattice)
        if (r > 0.0) s.v = {-x[0] / r, -x[1] / r, 0.0};
        return s;
    };
    // Behind the shock, at r < t (gamma - 1)/2, the gas is at rest with rho = ((gamma + 1)/(gamma - 1))^2
    // (16 at gamma 5/3) and all its kinetic energy made internal (e = 1/2); ahead of it, still
    // falling in at unit speed, adiabatically compressed to rho = 1 + t/r. Over r < 0.4, away from
    // the box's seams.
    const double gamma = p.real("gamma");
    pr.errors = [gamma](const Particles<2>& parts, double t) {
        const double rho2 = std::pow((gamma + 1.0) / (gamma - 1.0), 2.0);
        return l1_errors(parts, [t, gamma, rho2](const Vec<2>& x) {
            const double r = x.norm();
            if (r < 0.5 * (gamma - 1.0) * t) return std::tuple{rho2, Vec<2>(Vec<2>::Zero()), (gamma - 1.0) * rho2 * 0.5, 0.5};
            const double rho = 1.0 + t / r, pr0 = 1e-6 * std::pow(rho, gamma);
            return std::tuple{rho, Vec<2>(-x / r), pr0, pr0 / ((gamma - 1.0) * rho)};
        }, [](const Vec<2>& x) { return x.norm() < 0.4; });
    };
    return pr;
}

}  // namespace

CaseEntry noh_case() {
    return {"noh", "2D Noh implosion: post-shock density 16, shock at r = t/3 (cases/noh.py)", &noh_schema,
            [](const io::Params& p) { return lattice_estimate(p, 2, 2.0, 4.0 / 3.0, 1.0); },
            [](const io::Params& p, const RunOptions& opt) { return run_lattice(noh_problem(p), noh_schema(), p, opt); },
            &double_n};
}

}  // namespace rsph
