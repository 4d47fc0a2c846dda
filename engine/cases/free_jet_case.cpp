#include "cases/free_jet_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cases/scheme_keys.hpp"

namespace rsph {

using io::KeyType;

const io::Schema& free_jet_schema() {
    static const io::Schema schema = [] {
        io::Schema s;
        s.name = "free_jet";
        auto& k = s.keys;
        k.push_back(io::key("case", KeyType::string, std::nullopt, "case type").one_of({"free_jet"}));
        k.push_back(io::key("description", KeyType::string, "", "free text, copied to summary.json"));
        k.push_back(io::key("gas_constant", KeyType::real, "287", "specific gas constant R, J/(kg K)").greater_than(0.0));
        k.push_back(io::key("ambient.p", KeyType::real, "101000", "ambient pressure, Pa").greater_than(0.0));
        k.push_back(io::key("ambient.T", KeyType::real, "273", "ambient temperature, K").greater_than(0.0));
        k.push_back(io::key("jet.p", KeyType::real, "101000", "pressure of the injected gas, Pa").greater_than(0.0));
        k.push_back(io::key("jet.T", KeyType::real, "273", "temperature of the injected gas, K").greater_than(0.0));
        k.push_back(io::key("jet.on", KeyType::boolean, "true", "false: ambient box with outlets and no inflow"));
        k.push_back(io::key("gravity", KeyType::real, "0", "m/s^2 along -z; > 0: isothermal hydrostatic ambient p_a(z) at the outlets").at_least(0.0));
        k.push_back(io::key("nozzle.radius", KeyType::real, "8", "inlet radius, m").greater_than(0.0));
        k.push_back(io::key("nozzle.speed", KeyType::real, "500", "inlet velocity, m/s").greater_than(0.0));
        k.push_back(io::key("spacing", KeyType::real, std::nullopt, "particle spacing, m").greater_than(0.0));
        k.push_back(io::key("box.x", KeyType::real, std::nullopt, "box width in x, m (centred on the nozzle)").greater_than(0.0));
        k.push_back(io::key("box.y", KeyType::real, std::nullopt, "box width in y, m (centred on the nozzle)").greater_than(0.0));
        k.push_back(io::key("box.z", KeyType::real, std::nullopt, "box height above the nozzle, m").greater_than(0.0));
        k.push_back(io::key("t_end", KeyType::real, std::nullopt, "final time, s").greater_than(0.0));
        add_scheme_keys(s);
        return s;
    }();
    return schema;
}

FreeJetSetup free_jet_from_params(const io::Params& p) {
    FreeJetSetup s;
    s.gamma = p.real("gamma");
    s.gas_constant = p.real("gas_constant");
    s.ambient_p = p.real("ambient.p");
    s.ambient_T = p.real("ambient.T");
    s.jet_p = p.real("jet.p");
    s.jet_T = p.real("jet.T");
    s.jet_on = p.boolean("jet.on");
    s.nozzle_radius = p.real("nozzle.radius");
    s.nozzle_speed = p.real("nozzle.speed");
    s.spacing = p.real("spacing");
    s.box_x = p.real("box.x");
    s.box_y = p.real("box.y");
    s.box_z = p.real("box.z");
    s.h_factor = h_factor_of(p);
    s.gravity = p.real("gravity");
    if (s.nozzle_radius < s.spacing) p.fail("nozzle.radius", "must be at least one particle spacing");
    if (2.0 * s.nozzle_radius >= std::min(s.box_x, s.box_y)) p.fail("nozzle.radius", "the nozzle must fit inside the bottom face");
    if (s.box_z < 4.0 * s.spacing) p.fail("box.z", "must hold at least four particle spacings");
    io::check_run_estimate(p, free_jet_estimate(p, s));
    return s;
}

io::RunEstimate free_jet_estimate(const io::Params& p, const FreeJetSetup& s) {
    io::RunEstimate e;
    e.count_key = "spacing";
    e.dimension = 3;
    e.h_factor = s.h_factor;
    e.support_factor = support_factor_of(p);
    // The lattice of make_free_jet, counted in doubles, so that no key can wrap a count: the box's
    // cells and the ghost layers around them, and on top the inflow of t_end, but no more than a
    // box full of jet gas (the outlets let the gas out).
    const double dx = s.spacing;
    const double nx = std::max(1.0, std::round(s.box_x / dx)), ny = std::max(1.0, std::round(s.box_y / dx)),
                 nz = std::max(1.0, std::round(s.box_z / dx));
    const double g = jet_ghost_layers(s.h_factor, support_factor_of(p));
    const double t_end = p.real("t_end");
    e.fluid = nx * ny * nz;
    const double injected =
        s.jet_on ? std::min(std::numbers::pi * s.nozzle_radius * s.nozzle_radius * s.nozzle_speed * t_end / (dx * dx * dx),
                            e.fluid * std::max(1.0, s.jet_rho() / s.ambient_rho()))
                 : 0.0;
    e.particles = (nx + 2.0 * g) * (ny + 2.0 * g) * (nz + 2.0 * g) + std::ceil(injected);
    e.snapshot_particles = e.fluid + std::ceil(injected);
    e.count_detail = "spacing " + io::count_text(dx) + " in the " + io::count_text(s.box_x) + " x " +
                     io::count_text(s.box_y) + " x " + io::count_text(s.box_z) + " box (box.x, box.y, box.z) gives " +
                     io::count_text(e.particles) + " particles (" + io::count_text(e.fluid) + " fluid, " +
                     io::count_text(e.particles - e.fluid) + " ghosts and inflow)";
    // dt = cfl h / vsig at t = 0: 2c within the ambient, and c_a + c_j + 3 v_j where the inflow
    // meets the ambient gas at rest (stages/timestep.hpp)
    const double ca = std::sqrt(s.gamma * s.gas_constant * s.ambient_T), cj = std::sqrt(s.gamma * s.gas_constant * s.jet_T);
    const double vsig = std::max(2.0 * ca, s.jet_on ? ca + cj + 3.0 * s.nozzle_speed : 0.0);
    e.dt = p.real("cfl") * s.h_factor * dx / vsig;
    e.t_end = t_end;
    e.snapshots = io::snapshot_count(t_end, p.real("output.interval"));
    e.checkpoints = io::checkpoint_count(t_end, p.real("checkpoint.interval"));
    e.steps = io::step_count(t_end, e.dt, e.snapshots, e.checkpoints);
    return e;
}

}  // namespace rsph
