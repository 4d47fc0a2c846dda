#include "cases/scheme_keys.hpp"

namespace rsph {

using io::KeySpec;
using io::KeyType;

void add_scheme_keys(io::Schema& s) {
    auto& k = s.keys;
    k.push_back(io::key("scheme", KeyType::string, "rsph", "sph: standard SPH + Monaghan viscosity; gsph: Godunov SPH; rsph: random-choice SPH").one_of({"sph", "gsph", "rsph"}));
    k.push_back(io::key("riemann", KeyType::string, "hllc", "Riemann solver of the pair problem (gsph, rsph)").one_of({"hllc", "roe", "exact"}));
    k.push_back(io::key("integrator", KeyType::string, "auto", "auto: euler for sph, time_centred (eq. 25) for gsph and rsph").one_of({"auto", "euler", "symplectic_euler", "time_centred"}));
    k.push_back(io::key("gamma", KeyType::real, "1.4", "ratio of specific heats of the ideal gas").greater_than(1.0).at_most(10.0));
    k.push_back(io::key("cfl", KeyType::real, "0.25", "dt = cfl * min h / vsig, vsig = c_a + c_b - 3 min(0, v_ab.x_ab/r)").greater_than(0.0).at_most(1.0));
    std::vector<std::string> kernels;
    std::string own;
    for (const KernelKind kind : all_kernels) {
        kernels.emplace_back(kernel_name(kind));
        own += (own.empty() ? "" : ", ") + kernels.back() + " " + io::number_text(default_h_factor(kind));
    }
    k.push_back(io::key("kernel", KeyType::string, "gaussian", "smoothing kernel: gaussian (eqs. 19-20, support 3h), cubic_spline (M4), wendland_c2, wendland_c4 (Dehnen & Aly 2012; support 2h)").one_of(kernels));
    k.push_back(io::key("h_factor", KeyType::real, "auto", "h = h_factor * (m/rho)^(1/d), iterated with the density sum; auto: the kernel's own (" + own + "); with the Gaussian at 0.5 the iteration fails within steps (h < 0 at step 4 of Test 1), at 3 the 3D free jet takes 12.6 kB per particle, 37 times the neighbours of 0.9").or_word("auto").at_least(0.6).at_most(3.0));
    k.push_back(io::key("kernel_gradient", KeyType::string, "calibrated", "calibrated: kernel gradients divided by their lattice error, so the SPH gradient of a linear field on a uniform lattice is exact (1.1 % at h_factor 0.9 in 1D); plain: eq. (20) as it is").one_of({"calibrated", "plain"}));
    k.push_back(io::key("h_tolerance", KeyType::real, "1e-10", "relative residual of the h-rho iteration").greater_than(0.0).at_most(0.1));
    k.push_back(io::key("h_max_iterations", KeyType::integer, "60", "iterations of the h-rho Newton solve (each is a density sum over every particle)").at_least(1.0).at_most(1000.0));
    k.push_back(io::key("sph.alpha", KeyType::real, "1.0", "Monaghan viscosity alpha, eq. (17)").at_least(0.0).at_most(10.0));
    k.push_back(io::key("sph.beta", KeyType::real, "2.0", "Monaghan viscosity beta, eq. (17)").at_least(0.0).at_most(20.0));
    k.push_back(io::key("sph.eta", KeyType::real, "0.1", "eta of eq. (18)").greater_than(0.0).at_most(1.0));
    k.push_back(io::key("sph.energy_form", KeyType::string, "symmetric", "symmetric: eq. (11); own_pressure: (p_a/rho_a^2 + Pi/2), keeps e > 0 at extreme pressure jumps").one_of({"symmetric", "own_pressure"}));
    k.push_back(io::key("gsph.order", KeyType::integer, "1", "1: piecewise-constant states; 2: piecewise-linear (Inutsuka 2002)").one_of({"1", "2"}));
    k.push_back(io::key("rsph.sequence", KeyType::string, "van_der_corput", "sample sequence for epsilon").one_of({"van_der_corput", "uniform"}));
    k.push_back(io::key("rsph.seed", KeyType::integer, "0", "seed of the uniform sequence (offset of the van der Corput index)").at_least(0.0));
    k.push_back(io::key("rsph.sample_range", KeyType::real, "0.6", "w: epsilon in [-w, w] (Sec. 3.2)").at_least(0.0).at_most(1.0));
    k.push_back(io::key("output.interval", KeyType::real, "0", "time between snapshots (0: initial and final only); at least t_end / limits.max_snapshots").at_least(0.0));
    k.push_back(io::key("checkpoint.interval", KeyType::real, "0", "time between checkpoints (0: none); rsph run --restart DIR continues; at least t_end / limits.max_checkpoints").at_least(0.0));
    // What a run may ask of the machine, checked before anything is allocated (io/limits.hpp).
    // Fixed defaults, so that a case file is accepted alike everywhere; the machine's memory and
    // free disk are checked besides.
    k.push_back(io::key("limits.max_particles", KeyType::real, "5e7", "most particles at once (5e7: the 3D free jet at h_factor 0.9 in 60 GB, a 64 GiB machine); the memory the count needs is checked against the machine's besides").at_least(8.0).at_most(4294967295.0));
    k.push_back(io::key("limits.max_memory", KeyType::real, "0", "bytes of memory the estimate may reach (0: the machine's physical memory, or its cgroup limit)").at_least(0.0));
    k.push_back(io::key("limits.max_steps", KeyType::real, "1e7", "most time steps: estimated as t_end / dt from the initial states before the run, and counted during it (a run still short of t_end after this many stops, exit 3)").at_least(1.0));
    k.push_back(io::key("limits.max_snapshots", KeyType::real, "10000", "most snapshots (t_end / output.interval + 1); their bytes are checked against the free disk besides").at_least(2.0));
    k.push_back(io::key("limits.max_checkpoints", KeyType::real, "10000", "most checkpoints (t_end / checkpoint.interval)").at_least(1.0));
}

io::Params shared_params(const std::vector<std::string>& overrides) {
    io::Schema schema;
    schema.name = "shared keys";
    add_scheme_keys(schema);
    std::map<std::string, std::string> raw;
    io::apply_overrides(raw, overrides, "shared keys");
    return io::validate(raw, schema, "shared keys");
}

SchemeConfig scheme_from_params(const io::Params& p) {
    SchemeConfig c;
    c.kind = *parse_scheme_kind(p.string("scheme"));
    c.solver = *riemann::parse_solver_kind(p.string("riemann"));
    const std::string& integ = p.string("integrator");
    c.integrator = integ == "auto" ? (c.kind == SchemeKind::sph ? Integrator::euler : Integrator::time_centred)
                                   : *parse_integrator(integ);
    c.gamma = p.real("gamma");
    c.sph.alpha = p.real("sph.alpha");
    c.sph.beta = p.real("sph.beta");
    c.sph.eta = p.real("sph.eta");
    c.sph.energy_form = p.string("sph.energy_form") == "symmetric" ? SphEnergyForm::symmetric : SphEnergyForm::own_pressure;
    c.gsph.order = static_cast<int>(p.integer("gsph.order"));
    c.rsph.sequence = *riemann::parse_sequence_kind(p.string("rsph.sequence"));
    c.rsph.seed = static_cast<std::uint64_t>(p.integer("rsph.seed"));
    c.rsph.sample_range = p.real("rsph.sample_range");
    return c;  // gradient_scale: configure_step() (it needs the kernel and h_factor)
}

KernelKind kernel_of(const io::Params& p) { return *parse_kernel_kind(p.string("kernel")); }

double h_factor_of(const io::Params& p) {
    return p.string("h_factor") == "auto" ? default_h_factor(kernel_of(p)) : p.real("h_factor");
}

double support_factor_of(const io::Params& p) { return support_factor(kernel_of(p)); }

DensityParams density_from_params(const io::Params& p) {
    DensityParams d;
    d.h_factor = h_factor_of(p);
    d.tolerance = p.real("h_tolerance");
    d.max_iterations = static_cast<int>(p.integer("h_max_iterations"));
    return d;
}

}  // namespace rsph
