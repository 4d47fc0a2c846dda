#pragma once
// The 1D shock tube (Table 1): an equal-mass lattice on each side of x_interface, the ends
// closed either by far-field boundary particles or by wrapping the tube (periodic), and the
// exact Riemann solution to measure against (eq. 34).
#include <string>
#include <vector>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "riemann/exact.hpp"
#include "riemann/primitive.hpp"

namespace rsph {

enum class TubeBoundary { far_field, periodic };

struct ShockTubeSetup {
    double gamma = 1.4;
    riemann::Primitive left{1.0, 0.0, 1.0};   // (rho, v, p)
    riemann::Primitive right{0.125, 0.0, 0.1};
    double x_min = -0.5, x_max = 0.5, x_interface = 0.0;
    double mass = 0.003;
    double h_factor = 0.9;
    TubeBoundary boundary = TubeBoundary::far_field;
    // Lattice spacing = spacing_factor * mass / rho. With `match_density` (the default) the run
    // sets it to the kernel's lattice density ratio (kernels/lattice_ratios.hpp), so that the
    // density sum starts at left.rho and right.rho instead of above them by the lattice bias.
    bool match_density = true;
    double spacing_factor = 1.0;
};

// Boundary layers on each end, deep enough for the support of the particles next to them.
int far_field_layers(double h_factor, double support_factor);

// Fluid particles (and, for far_field, boundary particles) with IDs increasing in x, so the
// canonical pair orientation (lower ID = left) agrees with the tube's orientation. Spacing
// s.spacing_factor * mass / rho on each side; every particle starts with the density
// s.spacing_factor * mass / dx (the side's rho, the sum the density stage will find) and
// h = h_factor * mass / rho, which boundary particles keep.
Particles<1> make_shock_tube(const ShockTubeSetup& s, double support_factor, Box<1>& box);

struct TubeSample {
    double rho, v, p, e;
};

// The exact solution of the tube. With a periodic tube there is a second, mirrored Riemann
// problem at x_min == x_max; each point takes the solution of the nearer interface, which is
// exact until the two wave systems meet.
class ExactTube {
public:
    explicit ExactTube(const ShockTubeSetup& s);
    TubeSample operator()(double x, double t) const;

private:
    ShockTubeSetup s_;
    riemann::ExactSolution main_, mirror_;
};

struct L1Errors {
    double rho = 0, v = 0, p = 0, e = 0;
    std::size_t n = 0;
};

// eq. (34) over the fluid particles.
L1Errors shock_tube_l1(const ShockTubeSetup& s, const Particles<1>& parts, double t);

}  // namespace rsph
