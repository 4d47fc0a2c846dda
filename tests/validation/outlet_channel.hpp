#pragma once
#include "cases/scheme_keys.hpp"
// The 2D channel of the outlet tests (test_outlet.cpp) and of tests/diagnostics/outlet_noise.cpp:
// 48 x 16 fluid cells at unit spacing, rho = p = 1, periodic in y, with an outlet buffer (or
// frozen ghosts) at both ends.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "boundary/outlet_buffer.hpp"
#include "graph/step_context.hpp"
#include "graph/step_graph.hpp"

namespace rsph::test {

inline constexpr double gamma_air = 1.4;
inline constexpr int nx = 48, ny = 16;  // fluid cells; unit spacing, rho = p = 1, periodic in y

struct ChannelRun {
    double mass0 = 0.0, mass = 0.0;    // fluid mass in the channel, start and end
    double max_dv = 0.0, max_dp = 0.0;  // largest |v - U| and |p - 1| of the fluid at the end
    double dp_near = 0.0;               // the |p - 1| of largest size within 4 to 14 spacings of either end, signed
    double mean_p = 0.0, rms_v = 0.0;  // of the fluid at the end
    double mean_vx = 0.0;              // of the fluid at the end (a drift through the channel)
    std::uint64_t left = 0, entered = 0;
    std::size_t steps = 0;
};

// pulse: amplitude of a Gaussian pressure bump (width 3) at the channel's middle, made by the
// internal energy at uniform density; noise: a random velocity of +-noise per component added to
// the fluid (fixed seed); p_fluid: the fluid's pressure at the start (at uniform density), against
// an ambient pressure of 1.
inline ChannelRun run_channel(rsph::SchemeKind kind, double U, double t_end, bool buffer, double pulse = 0.0,
                              double noise = 0.0, double p_fluid = 1.0) {
    using Context = rsph::StepContext<2>;
    auto ctx = rsph::make_context<2>(rsph::shared_params({"kernel_gradient=plain", "cfl=0.3"}));
    ctx.scheme.kind = kind;
    ctx.scheme.gamma = gamma_air;
    const int g = static_cast<int>(std::ceil(3.0 * ctx.density.h_factor)) + 1;
    ctx.box.lo = rsph::Vec<2>(-g - 1.0, 0.0);  // room for the buffers beyond the channel's ends
    ctx.box.hi = rsph::Vec<2>(nx + g + 1.0, ny);
    ctx.box.periodic = {false, true};
    rsph::OutletBuffer<2> out;
    out.box.lo = rsph::Vec<2>(0.0, 0.0);
    out.box.hi = rsph::Vec<2>(nx, ny);
    out.box.periodic = {false, true};
    out.open = {{{true, true}, {false, false}}};
    out.layers = g;
    out.ambient_pressure = [](const rsph::Vec<2>&) { return 1.0; };
    out.ambient_mass = [](const rsph::Vec<2>&) { return 1.0; };
    const rsph::ParticleKind ghost = buffer ? rsph::ParticleKind::outlet : rsph::ParticleKind::boundary;
    std::uint64_t id = 0;
    for (int i = -g; i < nx + g; ++i)
        for (int j = 0; j < ny; ++j) {
            const bool fluid = i >= 0 && i < nx;
            ctx.parts.append(rsph::Vec<2>(i + 0.5, j + 0.5), rsph::Vec<2>(fluid || buffer ? U : 0.0, 0.0), 1.0, 1.0, 1.0,
                             1.0 / (gamma_air - 1.0), ctx.density.h_factor, id++,
                             fluid ? rsph::ParticleKind::fluid : ghost);
        }
    ChannelRun r;
    if (buffer) {
        ctx.ghost_states = [&](rsph::Particles<2>& p, const rsph::NeighbourCandidates& cand) {
            out.states<Context::kernel>(p, ctx.box, cand, gamma_air, [] {});
        };
        ctx.boundaries = [&](rsph::Particles<2>& p) {
            const auto c = out.exchange(p, id);
            r.left += c.left;
            r.entered += c.entered;
        };
    } else {  // frozen ghosts; fluid that leaves the channel is removed
        ctx.boundaries = [&](rsph::Particles<2>& p) {
            std::vector<std::uint8_t> remove(p.size(), 0);
            for (std::size_t i = 0; i < p.size(); ++i)
                remove[i] = p.kind[i] == rsph::ParticleKind::fluid && (p.x[i][0] < 0.0 || p.x[i][0] >= nx);
            r.left += p.compact(remove);
        };
    }
    // pressure exactly 1 with the lattice's summation density; ghosts with the fluid's h
    ctx.prepare();
    const double h_fluid = ctx.parts.h[static_cast<std::size_t>(nx / 2 * ny + g * ny)];
    for (std::size_t i = 0; i < ctx.parts.size(); ++i) {
        if (ctx.parts.kind[i] != rsph::ParticleKind::fluid) ctx.parts.h[i] = h_fluid;
        const double dx = (ctx.parts.x[i][0] - 0.5 * nx) / 3.0;
        ctx.parts.p[i] = ctx.parts.kind[i] == rsph::ParticleKind::fluid ? p_fluid + pulse * std::exp(-dx * dx) : 1.0;
        ctx.parts.e[i] = ctx.parts.p[i] / ((gamma_air - 1.0) * ctx.parts.rho[i]);
        ctx.parts.c[i] = std::sqrt(gamma_air * ctx.parts.p[i] / ctx.parts.rho[i]);
    }
    if (noise > 0.0) {
        std::mt19937_64 rng(12345);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (std::size_t i = 0; i < ctx.parts.size(); ++i)
            if (ctx.parts.kind[i] == rsph::ParticleKind::fluid) ctx.parts.v[i] += noise * rsph::Vec<2>(u(rng), u(rng));
    }
    ctx.stage_ghost_states();
    auto fluid_mass = [&] {
        double m = 0.0;
        for (std::size_t i = 0; i < ctx.parts.size(); ++i)
            if (ctx.parts.kind[i] == rsph::ParticleKind::fluid) m += ctx.parts.m[i];
        return m;
    };
    r.mass0 = fluid_mass();
    rsph::StepGraph<Context> graph(ctx);
    while (ctx.time < t_end) {
        ctx.dt_limit = t_end - ctx.time;
        graph.run_step();
    }
    r.mass = fluid_mass();
    r.steps = ctx.step;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ctx.parts.size(); ++i) {
        if (ctx.parts.kind[i] != rsph::ParticleKind::fluid) continue;
        ++n;
        r.mean_p += ctx.parts.p[i];
        r.rms_v += ctx.parts.v[i].squaredNorm();
        r.mean_vx += ctx.parts.v[i][0];
        r.max_dv = std::max(r.max_dv, (ctx.parts.v[i] - rsph::Vec<2>(U, 0.0)).norm());
        r.max_dp = std::max(r.max_dp, std::abs(ctx.parts.p[i] - 1.0));
        const double d = std::min(ctx.parts.x[i][0], nx - ctx.parts.x[i][0]);
        if (d >= 4.0 && d < 14.0 && std::abs(ctx.parts.p[i] - 1.0) > std::abs(r.dp_near)) r.dp_near = ctx.parts.p[i] - 1.0;
    }
    r.mean_p /= static_cast<double>(n);
    r.mean_vx /= static_cast<double>(n);
    r.rms_v = std::sqrt(r.rms_v / static_cast<double>(n));
    return r;
}

}  // namespace rsph::test
