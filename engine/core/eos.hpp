#pragma once
// Ideal-gas equation of state, eq. (4): p = (gamma - 1) rho e.
#include <cmath>

namespace rsph {

struct IdealGas {
    double gamma;

    double pressure(double rho, double e) const { return (gamma - 1.0) * rho * e; }
    double internal_energy(double rho, double p) const { return p / ((gamma - 1.0) * rho); }
    double sound_speed(double rho, double p) const { return std::sqrt(gamma * p / rho); }
};

}  // namespace rsph
