#include "cases/free_jet_case.hpp"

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
    s.h_factor = p.real("h_factor");
    s.gravity = p.real("gravity");
    if (s.nozzle_radius < s.spacing) p.fail("nozzle.radius", "must be at least one particle spacing");
    if (2.0 * s.nozzle_radius >= std::min(s.box_x, s.box_y)) p.fail("nozzle.radius", "the nozzle must fit inside the bottom face");
    if (s.box_z < 4.0 * s.spacing) p.fail("box.z", "must hold at least four particle spacings");
    return s;
}

}  // namespace rsph
