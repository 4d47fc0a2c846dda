#pragma once
// SPH gradients of rho, p and v for GSPH order 2:
//   grad f_a = sum_b (m_b / rho_b) (f_b - f_a) grad_a W(x_ab, h_a).
// Boundary particles carry a uniform far-field state: their gradients are zero.
#include <vector>

#include "core/box.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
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

template <int D, class Kernel>
void primitive_gradients(const Particles<D>& parts, const Box<D>& box, const NeighbourCandidates& nb,
                         PrimitiveGradients<D>& grad) {
    grad.rho.resize(parts.size());
    grad.p.resize(parts.size());
    grad.v.resize(parts.size());
    parallel_for(parts.size(), [&](std::size_t i) {
        Vec<D> gr = Vec<D>::Zero(), gp = Vec<D>::Zero();
        Mat<D> gv = Mat<D>::Zero();
        if (parts.kind[i] == ParticleKind::fluid) {
            for_each_partner<D, Kernel>(parts, box, nb.list[i], i, [&](std::uint32_t j, const Vec<D>& dx, double r) {
                const Vec<D> gw = Kernel::dw_dr(r, parts.h[i]) / r * dx;
                const double vol = parts.m[j] / parts.rho[j];
                gr += vol * (parts.rho[j] - parts.rho[i]) * gw;
                gp += vol * (parts.p[j] - parts.p[i]) * gw;
                gv += vol * (parts.v[j] - parts.v[i]) * gw.transpose();
            });
        }
        grad.rho[i] = gr;
        grad.p[i] = gp;
        grad.v[i] = gv;
    });
}

}  // namespace rsph
