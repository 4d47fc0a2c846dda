#include "cases/shock_tube.hpp"

#include <cmath>
#include <cstdlib>

#include "core/eos.hpp"
#include "io/limits.hpp"

namespace rsph {

int far_field_layers(double h_factor, double support_factor) {
    // Particles near the ends keep roughly the lattice spacing; 1.5x the support leaves room for
    // h to grow before the end is seen.
    return static_cast<int>(io::narrow_count(std::ceil(1.5 * support_factor * h_factor), 1e6, "far-field layers")) + 1;
}

Particles<1> make_shock_tube(const ShockTubeSetup& s, double support_factor, Box<1>& box) {
    const IdealGas eos{s.gamma};
    const bool periodic = s.boundary == TubeBoundary::periodic;
    box.lo[0] = s.x_min;
    box.hi[0] = s.x_max;
    box.periodic[0] = periodic;

    const double f = s.spacing_factor;
    double dxl = f * s.mass / s.left.rho, dxr = f * s.mass / s.right.rho;
    // Counted in doubles and narrowed only when they fit: an absurd mass cannot wrap them.
    const double most = io::max_indexable_particles;
    long nl = io::narrow_count(std::floor((s.x_interface - s.x_min) / dxl), most, "shock tube: left particles");
    long nr = io::narrow_count(std::floor((s.x_max - s.x_interface) / dxr), most, "shock tube: right particles");
    if (periodic) {
        // A whole number of cells per side, so the wrap joins the lattices without a gap.
        nl = std::max(1L, io::narrow_count(std::round((s.x_interface - s.x_min) / dxl), most, "shock tube: left particles"));
        nr = std::max(1L, io::narrow_count(std::round((s.x_max - s.x_interface) / dxr), most, "shock tube: right particles"));
        dxl = (s.x_interface - s.x_min) / static_cast<double>(nl);
        dxr = (s.x_max - s.x_interface) / static_cast<double>(nr);
    }
    const long nb = periodic ? 0 : far_field_layers(s.h_factor, support_factor);

    Particles<1> p;
    std::uint64_t id = 0;
    auto add = [&](double x, const riemann::Primitive& w, double dx, ParticleKind kind) {
        const double rho = f * s.mass / dx;  // the lattice density (== w.rho unless periodic adjusted it)
        const double e = eos.internal_energy(w.rho, w.p);
        Vec<1> pos, vel;
        pos[0] = x;
        vel[0] = w.u;
        const std::size_t i = p.append(pos, vel, s.mass, rho, eos.pressure(rho, e), e, s.h_factor * dx / f, id++, kind);
        p.c[i] = eos.sound_speed(rho, p.p[i]);
    };
    for (long i = nl + nb - 1; i >= 0; --i)
        add(s.x_interface - (static_cast<double>(i) + 0.5) * dxl, s.left, dxl,
            i >= nl ? ParticleKind::boundary : ParticleKind::fluid);
    for (long i = 0; i < nr + nb; ++i)
        add(s.x_interface + (static_cast<double>(i) + 0.5) * dxr, s.right, dxr,
            i >= nr ? ParticleKind::boundary : ParticleKind::fluid);
    return p;
}

ExactTube::ExactTube(const ShockTubeSetup& s)
    : s_(s), main_(s.left, s.right, s.gamma), mirror_(s.right, s.left, s.gamma) {}

TubeSample ExactTube::operator()(double x, double t) const {
    const IdealGas eos{s_.gamma};
    const bool periodic = s_.boundary == TubeBoundary::periodic;
    const double L = s_.x_max - s_.x_min;
    double dm = x - s_.x_interface;  // signed distance to each interface (nearest image if periodic)
    double dw = x - s_.x_min;
    if (periodic) {
        dm -= L * std::round(dm / L);
        dw -= L * std::round(dw / L);
    }
    const bool use_mirror = periodic && std::abs(dw) < std::abs(dm);
    riemann::Primitive w;
    if (t <= 0.0)
        w = use_mirror ? (dw < 0.0 ? s_.right : s_.left) : (dm < 0.0 ? s_.left : s_.right);
    else
        w = use_mirror ? mirror_.sample(dw / t) : main_.sample(dm / t);
    const double e = w.rho > 0.0 ? eos.internal_energy(w.rho, w.p) : 0.0;
    return {w.rho, w.u, w.p, e};
}

L1Errors shock_tube_l1(const ShockTubeSetup& s, const Particles<1>& parts, double t) {
    L1Errors err;
    const ExactTube exact(s);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (parts.kind[i] != ParticleKind::fluid) continue;
        const TubeSample ref = exact(parts.x[i][0], t);
        err.rho += std::abs(parts.rho[i] - ref.rho);
        err.v += std::abs(parts.v[i][0] - ref.v);
        err.p += std::abs(parts.p[i] - ref.p);
        err.e += std::abs(parts.e[i] - ref.e);
        ++err.n;
    }
    if (err.n) {
        const double inv = 1.0 / static_cast<double>(err.n);
        err.rho *= inv; err.v *= inv; err.p *= inv; err.e *= inv;
    }
    return err;
}

}  // namespace rsph
