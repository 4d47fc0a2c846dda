#pragma once
// SPH gradients of rho, p and v for GSPH order 2:
//   grad f_a = sum_b (m_b / rho_b) (f_b - f_a) grad_a W(x_ab, h_a),
// the kernel gradient times the scheme's gradient_scale (schemes/scheme_config.hpp).
// Boundary particles carry a uniform far-field state: their gradients are zero.
#include <cstdint>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "core/vector_clones.hpp"
#include "neighbours/candidates.hpp"
#include "neighbours/neighbour_lists.hpp"

namespace rsph {

// Per-step work data of GSPH order 2 (recomputed every step, so not part of the particle state,
// and not allocated by the other schemes).
template <int D>
struct PrimitiveGradients {
    std::vector<Vec<D>> rho;
    std::vector<Vec<D>> p;
    std::vector<Mat<D>> v;  // v[i](j, k) = d v_j / d x_k
};

// Per thread: one particle's partners and their kernel-gradient factors dW/dr(r, h_a) / r.
template <int D>
struct GradientScratch {
    std::vector<std::uint32_t> j;
    std::vector<Vec<D>> dx;
    std::vector<double> r, factor;
};

// The gradients of particles [begin, end).
template <int D, class Kernel>
[[RSPH_VECTOR_CLONES]] void primitive_gradients_range(const Particles<D>& parts, const Box<D>& box,
                                                      const NeighbourCandidates& nb, std::size_t begin, std::size_t end,
                                                      GradientScratch<D>& s, PrimitiveGradients<D>& grad,
                                                      double gradient_scale) {
    for (std::size_t i = begin; i < end; ++i) {
        Vec<D> gr = Vec<D>::Zero(), gp = Vec<D>::Zero();
        Mat<D> gv = Mat<D>::Zero();
        if (parts.kind[i] == ParticleKind::fluid) {
            // The partners first, then their kernel factors in one loop that vectorises (the
            // exp and two divisions per pair), then the sums in list order.
            s.j.clear();
            s.dx.clear();
            s.r.clear();
            for_each_partner<D, Kernel>(parts, box, nb.list[i], i, [&](std::uint32_t j, const Vec<D>& dx, double r) {
                s.j.push_back(j);
                s.dx.push_back(dx);
                s.r.push_back(r);
            });
            const std::size_t n = s.j.size();
            s.factor.resize(n);
            const double hi = parts.h[i];
            const double* r = s.r.data();
            double* f = s.factor.data();
            for (std::size_t k = 0; k < n; ++k) f[k] = Kernel::dw_dr(r[k], hi) / r[k] * gradient_scale;
            for (std::size_t k = 0; k < n; ++k) {
                const std::uint32_t j = s.j[k];
                const Vec<D> gw = f[k] * s.dx[k];
                const double vol = parts.m[j] / parts.rho[j];
                gr += vol * (parts.rho[j] - parts.rho[i]) * gw;
                gp += vol * (parts.p[j] - parts.p[i]) * gw;
                gv += vol * (parts.v[j] - parts.v[i]) * gw.transpose();
            }
        }
        grad.rho[i] = gr;
        grad.p[i] = gp;
        grad.v[i] = gv;
    }
}

template <int D, class Kernel>
void primitive_gradients(const Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb,
                         PrimitiveGradients<D>& grad, double gradient_scale) {
    grad.rho.resize(parts.size());
    grad.p.resize(parts.size());
    grad.v.resize(parts.size());
    tbb::enumerable_thread_specific<GradientScratch<D>> scratch;
    parallel_for_chunks(parts.size(), [&](std::size_t begin, std::size_t end) {
        primitive_gradients_range<D, Kernel>(parts, box, nb, begin, end, scratch.local(), grad, gradient_scale);
    });
}

}  // namespace rsph
