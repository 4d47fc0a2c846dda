#pragma once
// Problems on a periodic lattice (the multi-D validation cases: Kelvin-Helmholtz, Gresho-Chan,
// linear waves, Noh, Sedov-Taylor): a state function of position laid on a square (cubic) lattice
// of n particles per box side, each particle with the mass of its cell, m = rho(x) dV
// (unequal masses: density jumps and ramps are carried by the mass, the spacing is uniform), and
// h = h_factor dx = h_factor (m/rho)^(1/d). The case is periodic on every axis and has no
// boundary layer of its own; a problem may adjust the particles after the lattice is laid
// (Sedov's energy deposit). Its files and summary fields come from the driver alone.
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cases/conserved.hpp"
#include "cases/registry.hpp"
#include "cases/scheme_keys.hpp"
#include "driver/case_driver.hpp"
#include "io/limits.hpp"

namespace rsph {

struct LatticeState {
    double rho = 1.0;
    std::array<double, 3> v{};
    double p = 1.0;
};

template <int D>
struct LatticeProblem {
    const char* name = "";
    Box<D> box;      // periodic on every axis
    long cells = 0;  // particles along each side (the box is a cube, or a square)
    std::function<LatticeState(const Vec<D>&)> state;
    std::function<void(Particles<D>&)> adjust;  // optional, after the lattice is laid
    // optional: L1 errors of the fluid at time t against the exact solution (eq. 34's norms;
    // v as |v - v_exact|), for the summary and `rsph converge`
    std::function<ReferenceErrors(const Particles<D>&, double)> errors;
};

// The mean of |q_i - exact_i| over the fluid particles for which `in(x)` holds, field by field.
template <int D, class Exact, class In>
ReferenceErrors l1_errors(const Particles<D>& p, Exact&& exact, In&& in) {
    ReferenceErrors err;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid || !in(p.x[i])) continue;
        const auto [rho, v, pr, e] = exact(p.x[i]);  // v: Vec<D>
        err.rho += std::abs(p.rho[i] - rho);
        err.v += (p.v[i] - v).norm();
        err.p += std::abs(p.p[i] - pr);
        err.e += std::abs(p.e[i] - e);
        ++err.particles;
    }
    if (err.particles) {
        const double inv = 1.0 / static_cast<double>(err.particles);
        err.rho *= inv, err.v *= inv, err.p *= inv, err.e *= inv;
    }
    return err;
}

template <int D>
Particles<D> lay_lattice(const LatticeProblem<D>& pr, double h_factor, const IdealGas& eos) {
    const double dx = (pr.box.hi[0] - pr.box.lo[0]) / static_cast<double>(pr.cells);
    const double dv = std::pow(dx, D);
    long total = 1;
    for (int k = 0; k < D; ++k) total *= pr.cells;
    Particles<D> p;
    p.resize(static_cast<std::size_t>(total));
    for (long c = 0; c < total; ++c) {
        Vec<D> x;
        long rem = c;
        for (int k = 0; k < D; ++k) {  // x fastest
            x[k] = pr.box.lo[k] + (static_cast<double>(rem % pr.cells) + 0.5) * dx;
            rem /= pr.cells;
        }
        const LatticeState s = pr.state(x);
        const auto i = static_cast<std::size_t>(c);
        p.x[i] = x;
        for (int k = 0; k < D; ++k) p.v[i][k] = s.v[k];
        p.vhalf[i] = p.v[i];
        p.m[i] = s.rho * dv;
        p.rho[i] = s.rho;
        p.p[i] = s.p;
        p.e[i] = eos.internal_energy(s.rho, s.p);
        p.c[i] = eos.sound_speed(s.rho, s.p);
        p.h[i] = h_factor * dx;
        p.id[i] = static_cast<std::uint64_t>(c);
        p.kind[i] = ParticleKind::fluid;
    }
    if (pr.adjust) pr.adjust(p);
    return p;
}

// The case the driver runs: the lattice, no boundary layer, conserved totals in the summary.
template <int D, class Kernel>
struct LatticeCase {
    using Context = StepContext<D, Kernel>;
    const char* name;
    const io::Schema& schema_;
    const LatticeProblem<D>& problem;
    ConservedTotals start, end;
    std::size_t particles = 0;
    std::optional<ReferenceErrors> errors;

    const io::Schema& schema() const { return schema_; }
    io::UnitSystem units() const { return {}; }
    void set_up(Context& ctx) {
        ctx.box = problem.box;
        ctx.parts = lay_lattice(problem, ctx.density.h_factor, ctx.eos());
        start = conserved_totals(ctx.parts);
    }
    void initialise(Context&) {}
    void save(nlohmann::json& meta) const { meta["start"] = start.to_json(); }
    void restore(const io::CheckpointHeader& h) { start = h.read("start", ConservedTotals::from_json); }
    void finish(Context& ctx, const RunEnd& e) {
        end = conserved_totals(ctx.parts);
        particles = ctx.parts.size();
        if (problem.errors && e.failure.empty()) errors = problem.errors(ctx.parts, ctx.time);
    }
    void write_final(const std::filesystem::path&) const {}
    void summarise(nlohmann::json& j, const RunEnd&) const {
        j["particles"] = {{"fluid", particles}};
        j["conserved"] = {{"start", start.to_json()}, {"end", end.to_json()}};
        if (errors)
            j["l1"] = {{"rho", errors->rho}, {"v", errors->v}, {"p", errors->p}, {"e", errors->e}, {"particles", errors->particles}};
    }
};

template <int D>
CaseOutcome run_lattice(const LatticeProblem<D>& problem, const io::Schema& schema, const io::Params& p,
                        const RunOptions& opt) {
    return with_kernel<D>(kernel_of(p), [&]<class Kernel>() {
        LatticeCase<D, Kernel> c{problem.name, schema, problem, {}, {}, 0, std::nullopt};
        StepContext<D, Kernel> ctx;
        const RunEnd end = drive_case(c, ctx, p, opt);
        return case_outcome(end, p, D, c.particles, c.errors);
    });
}

// For `rsph converge`: level k doubles n k times.
inline std::string double_n(const io::Params& base, int level) {
    return "n=" + std::to_string(base.integer("n") << level);
}

// The schema of a lattice case: `case`, `description`, its own keys (`extra`), `n` (particles per
// box side), `t_end`, and the keys every case shares.
inline io::Schema lattice_schema(const char* name, const char* default_n, const char* default_t_end,
                                 const char* t_end_doc, std::vector<io::KeySpec> extra = {}) {
    io::Schema s;
    s.name = name;
    s.keys.push_back(io::key("case", io::KeyType::string, std::nullopt, "case type").one_of({name}));
    s.keys.push_back(io::key("description", io::KeyType::string, "", "free text, copied to summary.json"));
    for (auto& k : extra) s.keys.push_back(std::move(k));
    s.keys.push_back(io::key("n", io::KeyType::integer, default_n, "particles along each side of the box").at_least(4.0).at_most(1e5));
    s.keys.push_back(io::key("t_end", io::KeyType::real, default_t_end, t_end_doc).greater_than(0.0));
    add_scheme_keys(s);
    return s;
}

// The estimate of a lattice case: n^d particles; the first step from the fastest signal,
// cfl h / (2 c_max + 2 |v|_max).
inline io::RunEstimate lattice_estimate(const io::Params& p, int dimension, double side, double c_max, double v_max) {
    io::RunEstimate e;
    e.count_key = "n";
    e.dimension = dimension;
    e.h_factor = h_factor_of(p);
    e.support_factor = support_factor_of(p);
    const double n = static_cast<double>(p.integer("n"));
    e.fluid = std::pow(n, dimension);
    e.particles = e.snapshot_particles = e.fluid;
    e.count_detail = "n = " + io::count_text(n) + " per side in " + std::to_string(dimension) + "D gives " +
                     io::count_text(e.fluid) + " particles";
    e.dt = p.real("cfl") * e.h_factor * (side / n) / (2.0 * c_max + 2.0 * v_max);
    e.t_end = p.real("t_end");
    e.snapshots = io::snapshot_count(e.t_end, p.real("output.interval"));
    e.checkpoints = io::checkpoint_count(e.t_end, p.real("checkpoint.interval"));
    e.steps = io::step_count(e.t_end, e.dt, e.snapshots, e.checkpoints);
    io::check_run_estimate(p, e);
    return e;
}

}  // namespace rsph
