#pragma once
// The 3D free jet of Section 4.4: a box of ambient air at rest, a velocity inlet (a circle at the
// centre of the bottom face), a no-slip adiabatic wall on the rest of the bottom, and pressure
// outlets on the other five faces. SI units.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/box.hpp"
#include "core/eos.hpp"
#include "core/particles.hpp"

namespace rsph {

struct FreeJetSetup {
    double gamma = 1.4;
    double gas_constant = 287.0;           // J/(kg K)
    double ambient_p = 101000.0, ambient_T = 273.0;
    double jet_p = 101000.0, jet_T = 273.0;
    double nozzle_radius = 8.0, nozzle_speed = 500.0;
    double spacing = 4.0;                  // lattice spacing of the initial ambient and of the inflow
    double box_x = 64.0, box_y = 64.0, box_z = 128.0;  // x, y centred on the nozzle; z from the bottom
    double h_factor = 0.9;
    bool jet_on = true;                    // false: ambient box with outlets only (tests)
    double gravity = 0.0;                  // m/s^2 along -z; > 0: isothermal hydrostatic ambient

    double ambient_rho() const { return ambient_p / (gas_constant * ambient_T); }
    // Ambient pressure and density at height z: p_a exp(-g z / (R T_a)) (isothermal hydrostatics).
    double ambient_p_at(double z) const { return ambient_p * std::exp(-gravity * z / (gas_constant * ambient_T)); }
    double ambient_rho_at(double z) const { return ambient_p_at(z) / (gas_constant * ambient_T); }
    double jet_rho() const { return jet_p / (gas_constant * jet_T); }
    // Momentum-balance estimate of the head speed, v_j / (1 + sqrt(rho_a / rho_j)).
    double head_speed_estimate() const;
};

// Ghost layers outside the faces: deep enough for the support of the fluid next to them.
int jet_ghost_layers(double h_factor, double support_factor);

// Ambient fluid, outlet and wall ghosts (boundary, at rest, ambient state) and the inlet's
// reservoir (inlet, moving up at the nozzle speed with the jet state, Origin 1). Returns the
// next unused particle id.
std::uint64_t make_free_jet(const FreeJetSetup& s, double support_factor, Particles<3>& p, Box<3>& box);

// Jet-front distance: the 99th percentile of the height of jet gas (Origin 1, fluid) above the
// nozzle; 0 before any jet gas has entered. The top 1 % is left out so that a few particles
// thrown ahead do not define the front.
double jet_front_distance(const Particles<3>& p, double quantile = 0.99);

// Mass of fluid gas that came through the inlet.
double jet_mass(const Particles<3>& p);

}  // namespace rsph
