#pragma once
// Keys every case shares: scheme selection, Riemann solver, integrator, smoothing length, CFL,
// output. Case schemas add their own keys after these. Their defaults live here and nowhere else:
// every step context (of a case, of `rsph bench`, of a test) is configured from them.
#include <string>
#include <vector>

#include "core/eos.hpp"
#include "graph/step_context.hpp"
#include "io/params.hpp"
#include "kernels/kernel_table.hpp"
#include "kernels/lattice_ratios.hpp"
#include "schemes/scheme_config.hpp"
#include "stages/density.hpp"

namespace rsph {

void add_scheme_keys(io::Schema& schema);
SchemeConfig scheme_from_params(const io::Params& p);
KernelKind kernel_of(const io::Params& p);   // the `kernel` key
double h_factor_of(const io::Params& p);     // `h_factor`, or the kernel's own where it is auto
double support_factor_of(const io::Params& p);  // the kernel's support in units of h
DensityParams density_from_params(const io::Params& p);

// The shared keys alone, their defaults with `overrides` applied ("scheme=sph"): the parameters of
// a step context that no case file describes (rsph bench, tests).
io::Params shared_params(const std::vector<std::string>& overrides = {});

// The shared keys applied to a step context: scheme, density/h iteration, equation of state, CFL.
template <class Context>
void configure_step(Context& ctx, const io::Params& p) {
    ctx.scheme = scheme_from_params(p);
    ctx.density = density_from_params(p);
    ctx.cfl = p.real("cfl");
    ctx.scheme.gradient_scale = p.string("kernel_gradient") == "calibrated"
                                    ? 1.0 / lattice_ratios<typename Context::kernel>(ctx.density.h_factor).gradient
                                    : 1.0;
}

template <int D, class Kernel = GaussianKernel<D>>
StepContext<D, Kernel> make_context(const io::Params& p) {
    StepContext<D, Kernel> ctx;
    configure_step(ctx, p);
    return ctx;
}

}  // namespace rsph
