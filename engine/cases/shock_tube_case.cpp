#include "cases/shock_tube_case.hpp"

#include "cases/scheme_keys.hpp"

namespace rsph {

using io::KeyType;

const io::Schema& shock_tube_schema() {
    static const io::Schema schema = [] {
        io::Schema s;
        s.name = "shock_tube";
        auto& k = s.keys;
        k.push_back(io::key("case", KeyType::string, std::nullopt, "case type").one_of({"shock_tube"}));
        k.push_back(io::key("description", KeyType::string, "", "free text, copied to summary.json"));
        k.push_back(io::key("dimension", KeyType::integer, "1", "spatial dimension of the tube").one_of({"1"}));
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
    s.h_factor = p.real("h_factor");
    s.boundary = p.string("boundary") == "periodic" ? TubeBoundary::periodic : TubeBoundary::far_field;
    s.match_density = p.boolean("match_density");
    if (!(s.x_max > s.x_min)) p.fail("x_max", "must be greater than x_min");
    if (!(s.x_interface > s.x_min && s.x_interface < s.x_max)) p.fail("x_interface", "must lie inside (x_min, x_max)");
    const double dx = std::max(s.mass / s.left.rho, s.mass / s.right.rho);
    if (s.x_max - s.x_interface < 2.0 * dx || s.x_interface - s.x_min < 2.0 * dx)
        p.fail("mass", "too large: fewer than two particles on one side of the tube");
    return s;
}

}  // namespace rsph
