#pragma once
// Keys every case shares: scheme selection, Riemann solver, integrator, smoothing length, CFL,
// output. Case schemas add their own keys after these.
#include "core/eos.hpp"
#include "io/params.hpp"
#include "kernels/lattice_ratios.hpp"
#include "schemes/scheme_config.hpp"
#include "stages/density.hpp"

namespace rsph {

void add_scheme_keys(io::Schema& schema);
SchemeConfig scheme_from_params(const io::Params& p);
DensityParams density_from_params(const io::Params& p);

// The shared keys applied to a step context: scheme, density/h iteration, equation of state, CFL.
template <class Context>
void configure_step(Context& ctx, const io::Params& p) {
    ctx.scheme = scheme_from_params(p);
    ctx.density = density_from_params(p);
    ctx.eos = IdealGas{ctx.scheme.gamma};
    ctx.cfl = p.real("cfl");
    if (p.string("kernel_gradient") == "calibrated")
        ctx.scheme.gradient_scale = 1.0 / lattice_ratios<typename Context::kernel>(ctx.density.h_factor).gradient;
}

}  // namespace rsph
