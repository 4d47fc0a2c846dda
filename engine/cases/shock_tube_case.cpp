#include "cases/shock_tube_case.hpp"

#include <algorithm>
#include <cmath>

#include "cases/scheme_keys.hpp"
#include "core/eos.hpp"

namespace rsph {

using io::KeyType;

const io::Schema& shock_tube_schema() {
    static const io::Schema schema = [] {
        io::Schema s;
        s.name = "shock_tube";
        auto& k = s.keys;
        k.push_back(io::key("case", KeyType::string, std::nullopt, "case type").one_of({"shock_tube"}));
        k.push_back(io::key("description", KeyType::string, "", "free text, copied to summary.json"));
        for (const char* side : {"left", "right"}) {
            const std::string sd = side;
            k.push_back(io::key(sd + ".rho", KeyType::real, std::nullopt, sd + " state density").greater_than(0.0));
            k.push_back(io::key(sd + ".p", KeyType::real, std::nullopt, sd + " state pressure").greater_than(0.0));
            k.push_back(io::key(sd + ".v", KeyType::real, "0", sd + " state velocity"));
        }
        k.push_back(io::key("x_min", KeyType::real, std::nullopt, "left end of the tube"));
        k.push_back(io::key("x_max", KeyType::real, std::nullopt, "right end of the tube"));
        k.push_back(io::key("x_interface", KeyType::real, "0", "initial discontinuity"));
        k.push_back(io::key("mass", KeyType::real, std::nullopt, "particle mass (equal for all; spacing = mass/rho, see match_density)").greater_than(0.0));
        k.push_back(io::key("t_end", KeyType::real, std::nullopt, "final time t_f").greater_than(0.0));
        k.push_back(io::key("boundary", KeyType::string, "far_field", "far_field: boundary particles with the far-field states; periodic: the tube wraps").one_of({"far_field", "periodic"}));
        k.push_back(io::key("match_density", KeyType::boolean, "true",
                            "stretch the lattices by the kernel's lattice sum so that the density sum starts at "
                            "left.rho / right.rho (false: spacing = mass/rho, the sum then starts high by the "
                            "kernel's lattice bias, 6.9e-4 at h_factor 0.9)"));
        add_scheme_keys(s);
        return s;
    }();
    return schema;
}

ShockTubeSetup shock_tube_from_params(const io::Params& p) {
    ShockTubeSetup s;
    s.gamma = p.real("gamma");
    s.left = {p.real("left.rho"), p.real("left.v"), p.real("left.p")};
    s.right = {p.real("right.rho"), p.real("right.v"), p.real("right.p")};
    s.x_min = p.real("x_min");
    s.x_max = p.real("x_max");
    s.x_interface = p.real("x_interface");
    s.mass = p.real("mass");
    s.h_factor = h_factor_of(p);
    s.boundary = p.string("boundary") == "periodic" ? TubeBoundary::periodic : TubeBoundary::far_field;
    s.match_density = p.boolean("match_density");
    if (!(s.x_max > s.x_min)) p.fail("x_max", "must be greater than x_min");
    if (!std::isfinite(s.x_max - s.x_min)) p.fail("x_max", "x_max - x_min must be a finite length");
    if (!(s.x_interface > s.x_min && s.x_interface < s.x_max)) p.fail("x_interface", "must lie inside (x_min, x_max)");
    const double dx = std::max(s.mass / s.left.rho, s.mass / s.right.rho);
    if (s.x_max - s.x_interface < 2.0 * dx || s.x_interface - s.x_min < 2.0 * dx)
        p.fail("mass", "too large: fewer than two particles on one side of the tube");
    io::check_run_estimate(p, shock_tube_estimate(p, s));
    return s;
}

io::RunEstimate shock_tube_estimate(const io::Params& p, const ShockTubeSetup& s) {
    io::RunEstimate e;
    e.count_key = "mass";
    e.dimension = 1;
    e.h_factor = s.h_factor;
    e.support_factor = support_factor_of(p);
    // The lattice spacing as make_shock_tube lays it, up to match_density's stretch (1 + 7e-4 at
    // h_factor 0.9): counted in doubles, so that no key can wrap a count.
    const double dxl = s.mass / s.left.rho, dxr = s.mass / s.right.rho;
    const bool periodic = s.boundary == TubeBoundary::periodic;
    const double nl = periodic ? std::max(1.0, std::round((s.x_interface - s.x_min) / dxl))
                               : std::floor((s.x_interface - s.x_min) / dxl);
    const double nr = periodic ? std::max(1.0, std::round((s.x_max - s.x_interface) / dxr))
                               : std::floor((s.x_max - s.x_interface) / dxr);
    const double nb = periodic ? 0.0 : 2.0 * far_field_layers(s.h_factor, support_factor_of(p));
    e.fluid = nl + nr;
    e.particles = e.fluid + nb;
    e.snapshot_particles = e.particles;
    e.count_detail = "mass " + io::count_text(s.mass) + " over the tube's length " + io::count_text(s.x_max - s.x_min) +
                     " gives " + io::count_text(e.particles) + " particles (" + io::count_text(nl) + " left, " +
                     io::count_text(nr) + " right, " + io::count_text(nb) + " far-field)";
    // dt = cfl h / vsig over the pairs at t = 0: within each side vsig = 2c, across the interface
    // c_l + c_r + 3 max(0, v_l - v_r) (stages/timestep.hpp)
    const IdealGas eos{s.gamma};
    const double cl = eos.sound_speed(s.left.rho, s.left.p), cr = eos.sound_speed(s.right.rho, s.right.p);
    const double vsig = std::max({2.0 * cl, 2.0 * cr, cl + cr + 3.0 * std::max(0.0, s.left.u - s.right.u)});
    e.dt = p.real("cfl") * s.h_factor * std::min(dxl, dxr) / vsig;
    e.t_end = p.real("t_end");
    e.snapshots = io::snapshot_count(e.t_end, p.real("output.interval"));
    e.checkpoints = io::checkpoint_count(e.t_end, p.real("checkpoint.interval"));
    e.steps = io::step_count(e.t_end, e.dt, e.snapshots, e.checkpoints);
    return e;
}

}  // namespace rsph
