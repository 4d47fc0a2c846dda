#include "cases/free_jet.hpp"

#include <algorithm>
#include <cmath>

#include "io/limits.hpp"

namespace rsph {

double FreeJetSetup::head_speed_estimate() const {
    return nozzle_speed / (1.0 + std::sqrt(ambient_rho() / jet_rho()));
}

int jet_ghost_layers(double h_factor, double support_factor) {
    return static_cast<int>(io::narrow_count(std::ceil(support_factor * h_factor), 1e6, "jet ghost layers")) + 1;
}

std::uint64_t make_free_jet(const FreeJetSetup& s, double support_factor, Particles<3>& p, Box<3>& box) {
    const IdealGas eos{s.gamma};
    const double dx = s.spacing;
    // Counted in doubles and narrowed only when they fit: a box key cannot wrap them.
    const auto axis = [&](double extent, const char* what) {
        return static_cast<int>(io::narrow_count(std::max(1.0, std::round(extent / dx)), 1e9, what));
    };
    const int nx = axis(s.box_x, "free jet: cells along x"), ny = axis(s.box_y, "free jet: cells along y"),
              nz = axis(s.box_z, "free jet: cells along z");
    io::narrow_count(static_cast<double>(nx) * ny * nz, io::max_indexable_particles, "free jet: particles");
    box.lo = Vec<3>(-0.5 * nx * dx, -0.5 * ny * dx, 0.0);
    box.hi = Vec<3>(0.5 * nx * dx, 0.5 * ny * dx, nz * dx);
    box.periodic = {false, false, false};
    const int g = jet_ghost_layers(s.h_factor, support_factor);
    const double rho_j = s.jet_rho();
    const double m_j = rho_j * dx * dx * dx;
    const double e_j = eos.internal_energy(rho_j, s.jet_p);
    const double h = s.h_factor * dx;
    std::uint64_t id = 0;
    for (int k = -g; k < nz + g; ++k)
        for (int j = -g; j < ny + g; ++j)
            for (int i = -g; i < nx + g; ++i) {
                const Vec<3> x(box.lo[0] + (i + 0.5) * dx, box.lo[1] + (j + 0.5) * dx, (k + 0.5) * dx);
                const bool inside = i >= 0 && i < nx && j >= 0 && j < ny && k >= 0 && k < nz;
                const bool nozzle = s.jet_on && k < 0 && x[0] * x[0] + x[1] * x[1] < s.nozzle_radius * s.nozzle_radius;
                std::size_t n;
                if (nozzle) {
                    n = p.append(x, Vec<3>(0.0, 0.0, s.nozzle_speed), m_j, rho_j, s.jet_p, e_j, h, id++,
                                 ParticleKind::inlet, 1);
                } else {
                    const double rho_a = s.ambient_rho_at(x[2]), p_a = s.ambient_p_at(x[2]);
                    n = p.append(x, Vec<3>::Zero(), rho_a * dx * dx * dx, rho_a, p_a, eos.internal_energy(rho_a, p_a), h,
                                 id++, inside ? ParticleKind::fluid : k < 0 ? ParticleKind::wall : ParticleKind::outlet, 0);
                }
                p.c[n] = eos.sound_speed(p.rho[n], p.p[n]);
            }
    return id;
}

double jet_front_distance(const Particles<3>& p, double quantile) {
    std::vector<double> z;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == ParticleKind::fluid && p.origin[i] == 1) z.push_back(p.x[i][2]);
    if (z.empty()) return 0.0;
    const std::size_t k = std::min(z.size() - 1, static_cast<std::size_t>(std::floor(quantile * static_cast<double>(z.size() - 1))));
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(k), z.end());
    return z[k];
}

double jet_mass(const Particles<3>& p) {
    double m = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == ParticleKind::fluid && p.origin[i] == 1) m += p.m[i];
    return m;
}

}  // namespace rsph
