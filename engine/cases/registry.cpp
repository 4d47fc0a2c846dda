#include "cases/registry.hpp"

#include <cmath>
#include <cstdio>

#include "cases/free_jet_case.hpp"
#include "cases/free_jet_run.hpp"
#include "cases/initial_conditions_case.hpp"
#include "cases/shock_tube_case.hpp"
#include "cases/shock_tube_run.hpp"

namespace rsph {

// The cases on a periodic lattice, each in its own file (cases/lattice_case.hpp).
CaseEntry kelvin_helmholtz_case();
CaseEntry gresho_case();
CaseEntry linear_wave_case();
CaseEntry noh_case();
CaseEntry sedov_case();

namespace {

template <class Result>
CaseOutcome outcome_of(const Result& r) {
    CaseOutcome o;
    o.failure = r.failure;
    o.steps = r.steps;
    o.wall_seconds = r.wall_seconds;
    return o;
}

CaseOutcome shock_tube_outcome(const io::Params& params, const RunOptions& opt) {
    const ShockTubeResult r = run_shock_tube(params, opt);
    CaseOutcome o = outcome_of(r);
    if (!r.failure.empty()) return o;
    o.errors = ReferenceErrors{r.l1.rho, r.l1.v, r.l1.p, r.l1.e, r.l1.n};
    char line[512];
    std::snprintf(line, sizeof line, "%s: %s, %llu steps to t = %g in %.2f s; L1 rho %.6f v %.6f p %.6f e %.6f -> %s",
                  params.source.c_str(), params.string("scheme").c_str(), static_cast<unsigned long long>(r.steps),
                  r.time, r.wall_seconds, r.l1.rho, r.l1.v, r.l1.p, r.l1.e, opt.out ? opt.out->string().c_str() : "-");
    o.lines.push_back(line);
    return o;
}

CaseOutcome free_jet_outcome(const io::Params& params, const RunOptions& opt) {
    const FreeJetResult r = run_free_jet(params, opt);
    CaseOutcome o = outcome_of(r);
    if (!r.failure.empty()) return o;
    char line[512];
    std::snprintf(line, sizeof line, "%s: %s, %llu steps to t = %g s in %.1f s (%.3g particle-updates/s), %zu particles at the end",
                  params.source.c_str(), params.string("scheme").c_str(), static_cast<unsigned long long>(r.steps),
                  r.time, r.wall_seconds, r.updates_per_second, r.final_state.size());
    o.lines.push_back(line);
    std::snprintf(line, sizeof line, "%10s %14s %22s", "t [s]", "jet front [m]", "momentum estimate [m]");
    o.lines.push_back(line);
    for (const auto& f : r.front) {
        std::snprintf(line, sizeof line, "%10.4g %14.4g %22.4g", f.time, f.front, f.estimate);
        o.lines.push_back(line);
    }
    return o;
}

// A level halves the particle mass (the tube's resolution key).
std::string halve_mass(const io::Params& base, int level) {
    char m[64];
    std::snprintf(m, sizeof m, "mass=%.17g", base.real("mass") / std::pow(2.0, level));
    return m;
}

}  // namespace

const std::vector<CaseEntry>& case_registry() {
    static const std::vector<CaseEntry> cases = [] {
        std::vector<CaseEntry> c;
        c.push_back({"shock_tube", "1D Riemann problem between two states (Table 1), scored against the exact solution",
                     &shock_tube_schema,
                     [](const io::Params& p) { return shock_tube_estimate(p, shock_tube_from_params(p)); },
                     &shock_tube_outcome, &halve_mass});
        c.push_back({"free_jet", "3D jet into a box of ambient gas through a nozzle in its floor (Sec. 4.3)",
                     &free_jet_schema, [](const io::Params& p) { return free_jet_estimate(p, free_jet_from_params(p)); },
                     &free_jet_outcome, {}});
        c.push_back({"initial_conditions", "any problem from an HDF5 IC file (SWIFT/GADGET layout) or an rsph snapshot",
                     &initial_conditions_schema, &initial_conditions_estimate, &run_initial_conditions, {}});
        for (auto entry : {kelvin_helmholtz_case, gresho_case, linear_wave_case, noh_case, sedov_case})
            c.push_back(entry());
        return c;
    }();
    return cases;
}

const CaseEntry& find_case(const std::string& name, const std::string& source) {
    std::string known;
    for (const auto& c : case_registry()) {
        if (c.name == name) return c;
        known += (known.empty() ? "" : ", ") + c.name;
    }
    throw io::ParamError(source + ": key 'case': unknown case '" + name + "' (known: " + known + ")");
}

}  // namespace rsph
