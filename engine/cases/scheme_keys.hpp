#pragma once
// Keys every case shares: scheme selection, Riemann solver, integrator, smoothing length, CFL,
// output. Case schemas add their own keys after these.
#include "io/params.hpp"
#include "schemes/scheme_config.hpp"
#include "stages/density.hpp"

namespace rsph {

void add_scheme_keys(io::Schema& schema);
SchemeConfig scheme_from_params(const io::Params& p);
DensityParams density_from_params(const io::Params& p);

}  // namespace rsph
