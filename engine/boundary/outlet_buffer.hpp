#pragma once
// Pressure outlets as a buffer of ghosts that moves with the gas (in the manner of the open
// boundaries of Tafuni et al. 2018, Comput. Methods Appl. Mech. Engrg. 342, 604), so that an
// outlet neither holds gas back nor draws it out:
// - state, after every density stage: p = p_a(x), the prescribed ambient pressure; rho and v the
//   fluid's, extrapolated with zero normal gradient: a kernel-weighted mean over the fluid in
//   reach, layer by layer outward (each layer also averages the layers inside it), so that every
//   ghost of a column has the velocity of the gas at the face; e = p / ((gamma - 1) rho). Under
//   gravity what is extrapolated is rho / p_a(x), which a hydrostatic isothermal ambient holds
//   constant. Why rho and not e: the pressure force between a particle and a ghost goes as
//   p/rho^2 (SPH) or p* (1/rho_a^2 + 1/rho_b^2) (GSPH, RSPH), so a ghost pushes like gas at p_a
//   only when its density is the gas's. Ghosts that took the gas's e instead would be denser than
//   gas that has expanded below p_a (rho = p_a / ((gamma - 1) e) > rho_gas) and push less than it:
//   gas below p_a would be drawn out and gas above p_a held in, the opposite of an outlet. Like any outlet that fixes the pressure, it reflects sound as an open
//   pipe end does, with the opposite sign (test: 35-65 % of a pulse's amplitude comes back);
// - motion: a ghost beyond one face moves along its normal with the normal part of its velocity
//   (vhalf), so columns stay columns and move with the gas next to them: the gas is never squeezed
//   against, or pulled away from, the ghosts; a ghost beyond two or more faces (an edge or corner)
//   stays put;
// - exchange, after every step: fluid that leaves the box becomes a ghost where it is; a ghost
//   that enters the box becomes fluid, and a new ghost takes its place `depth` further out in the
//   same column, unless a ghost already sits within half a spacing of that point; ghosts more
//   than `depth` outside are deleted, in batches. All in index order, in one compaction pass, so
//   the result does not depend on the thread count. Why the "unless": gas that crosses a face
//   back and forth (out as a ghost, back in as fluid) would otherwise leave a new ghost at the
//   same far point on every return; such ghosts coincide, move as one and enter as a clump of
//   coincident gas that no pressure can part, and a clump of coincident particles makes the
//   pair forces blow up.
// Gas at rest stays at rest (the ghosts then hold the ambient state) and a uniform flow through
// the box stays uniform (tests/validation/test_outlet.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/box.hpp"
#include "core/eos.hpp"
#include "core/parallel.hpp"
#include "core/particles.hpp"
#include "neighbours/candidates.hpp"

namespace rsph {

template <int D>
struct OutletBuffer {
    Box<D> box;                                 // the fluid's domain
    std::array<std::array<bool, 2>, D> open{};  // open[k][0]: face x_k = lo_k is an outlet; [1]: hi_k
    double spacing = 1.0;                       // lattice spacing: ghost columns are `spacing` apart
    int layers = 4;                             // ghost layers: depth = layers * spacing
    std::function<double(const Vec<D>&)> ambient_pressure;
    std::function<double(const Vec<D>&)> ambient_mass;  // of a new ghost at x (lattice mass)

    double depth() const { return layers * spacing; }

    // Whether x lies beyond an outlet face on axis k, and how far.
    bool beyond(const Vec<D>& x, int k) const {
        return (open[k][0] && x[k] < box.lo[k]) || (open[k][1] && x[k] >= box.hi[k]);
    }
    double outside(const Vec<D>& x, int k) const {
        if (open[k][0] && x[k] < box.lo[k]) return box.lo[k] - x[k];
        if (open[k][1] && x[k] >= box.hi[k]) return x[k] - box.hi[k];
        return 0.0;
    }
    bool beyond_any(const Vec<D>& x) const {
        for (int k = 0; k < D; ++k)
            if (beyond(x, k)) return true;
        return false;
    }
    // The one axis on which x lies beyond an outlet face, -1 if none, -2 if several.
    int face_axis(const Vec<D>& x) const {
        int axis = -1;
        for (int k = 0; k < D; ++k)
            if (beyond(x, k)) axis = axis == -1 ? k : -2;
        return axis;
    }
    double distance_outside(const Vec<D>& x) const {
        double d = 0.0;
        for (int k = 0; k < D; ++k) d = std::max(d, outside(x, k));
        return d;
    }
    bool inside(const Vec<D>& x) const {
        for (int k = 0; k < D; ++k)
            if (x[k] < box.lo[k] || x[k] >= box.hi[k]) return false;
        return true;
    }

    // The ghosts' state from the fluid (after the density stage; lists from the neighbour stage),
    // layer by layer outward; within a layer the ghosts are independent.
    // share() runs after each layer: in a distributed run the halo copies of its ghosts then take
    // their owners' states before the next layer reads them (StepContext::share_states).
    template <class Kernel, class Share>
    void states(Particles<D>& p, const Box<D>& domain, const NeighbourCandidates& cand, double gamma, Share&& share) const {
        const std::size_t n = p.size();
        std::vector<std::int32_t> layer(n, -1);  // -1: not an outlet ghost
        std::vector<std::vector<std::uint32_t>> by_layer(static_cast<std::size_t>(layers) + 1);
        for (std::size_t i = 0; i < n; ++i)
            if (p.kind[i] == ParticleKind::outlet) {
                layer[i] = std::min(layers, static_cast<int>(distance_outside(p.x[i]) / spacing));
                by_layer[static_cast<std::size_t>(layer[i])].push_back(static_cast<std::uint32_t>(i));
            }
        // the density relative to the ambient pressure there, rho / p_a(x): what the ghosts
        // extrapolate, so that an ambient in hydrostatic balance (isothermal: rho proportional
        // to p_a) continues into the buffer unchanged; without gravity, plainly the density
        std::vector<double> q(n, 0.0);
        parallel_for(n, [&](std::size_t i) {
            if (p.kind[i] == ParticleKind::fluid) q[i] = p.rho[i] / ambient_pressure(p.x[i]);
        });
        for (int L = 0; L <= layers; ++L) {
            const auto& ghosts = by_layer[static_cast<std::size_t>(L)];
            parallel_for_blocks<GhostScratch>(ghosts.size(), parallel_grain,
                                              [&](std::size_t k0, std::size_t k1, GhostScratch& s) {
                                                  for (std::size_t k = k0; k < k1; ++k)
                                                      ghost_state<Kernel>(p, domain, cand.list[ghosts[k]], layer.data(),
                                                                          q.data(), L, ghosts[k], gamma, s);
                                              });
            share();
            for (const std::uint32_t g : ghosts) q[g] = p.rho[g] / p.p[g];  // as ghost_state sets it
        }
    }

    // per thread: one ghost's partners in reach (fluid or inner layers), their distances and weights
    struct GhostScratch {
        std::vector<std::uint32_t> f;
        std::vector<double> r, w;
    };

    // Ghost g of layer L: the kernel-weighted mean of q = rho / p_a(x) and of v over the partners
    // in reach, and rho = p_a q at the ghost. The weights are evaluated together (the kernel's
    // array form, which vectorises), the sums one by one in list order.
    template <class Kernel>
    void ghost_state(Particles<D>& p, const Box<D>& domain, const std::vector<std::uint32_t>& list,
                     const std::int32_t* layer, double* q, int L, std::size_t g, double gamma,
                     GhostScratch& s) const {
        s.f.resize(list.size());
        s.r.resize(list.size());
        s.w.resize(list.size());
        const double support = Kernel::support(p.h[g]);
        std::size_t m = 0;  // partners kept: the fluid and the ghosts of the layers inside this one
        for (const std::uint32_t f : list) {
            const double r = domain.displacement(p.x[g], p.x[f]).norm();
            s.f[m] = f;
            s.r[m] = r;
            m += (p.kind[f] == ParticleKind::fluid || (layer[f] >= 0 && layer[f] < L)) && r < support;
        }
        Kernel::w(s.r.data(), m, p.h[g], s.w.data());
        const double* w = s.w.data();
        double sw = 0.0, sq = 0.0;
        Vec<D> sv = Vec<D>::Zero();
        for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t f = s.f[k];
            sw += w[k];
            sq += w[k] * q[f];
            sv += w[k] * p.v[f];
        }
        p.p[g] = ambient_pressure(p.x[g]);
        if (sw > 0.0) {
            p.rho[g] = p.p[g] * (sq / sw);
            p.v[g] = sv / sw;
        }
        q[g] = p.rho[g] / p.p[g];
        p.e[g] = p.p[g] / ((gamma - 1.0) * p.rho[g]);
        p.c[g] = std::sqrt(gamma * p.p[g] / p.rho[g]);
        const int k = face_axis(p.x[g]);
        p.vhalf[g] = Vec<D>::Zero();
        if (k >= 0) p.vhalf[g][k] = p.v[g][k];
    }

    struct Counts {
        std::uint64_t entered = 0, left = 0;  // fluid particles that came in / went out
        std::uint64_t not_refilled = 0;       // entries whose new ghost would have sat on another
    };

    // The outlet ghosts by lattice cell, to ask whether one sits near a point (built on demand).
    struct GhostCells {
        double spacing;
        std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
        std::uint64_t key(const std::array<std::int64_t, D>& c) const {
            std::uint64_t k = 0;
            for (int d = 0; d < D; ++d) k = k * 0x100000001b3ULL ^ static_cast<std::uint64_t>(c[d] + (1LL << 40));
            return k;
        }
        std::array<std::int64_t, D> cell(const Vec<D>& x) const {
            std::array<std::int64_t, D> c{};
            for (int d = 0; d < D; ++d) c[d] = static_cast<std::int64_t>(std::floor(x[d] / spacing));
            return c;
        }
        void insert(const Vec<D>& x, std::size_t i) { cells[key(cell(x))].push_back(i); }
        // Whether a ghost lies closer than r (<= spacing) to x.
        bool any_within(const Particles<D>& p, const Vec<D>& x, double r) const {
            const auto c0 = cell(x);
            std::array<std::int64_t, D> c{};
            for (int m = 0; m < ipow3(); ++m) {
                int rest = m;
                for (int d = 0; d < D; ++d, rest /= 3) c[d] = c0[d] + rest % 3 - 1;
                const auto it = cells.find(key(c));
                if (it == cells.end()) continue;
                for (const std::size_t j : it->second)
                    if (p.kind[j] == ParticleKind::outlet && (p.x[j] - x).norm() < r) return true;
            }
            return false;
        }
        static constexpr int ipow3() { int r = 1; for (int d = 0; d < D; ++d) r *= 3; return r; }
    };

    // After a step: the exchanges between fluid and buffer. New ghosts get ids from next_id.
    Counts exchange(Particles<D>& p, std::uint64_t& next_id) const {
        Counts counts;
        const std::size_t n = p.size();
        std::vector<std::uint8_t> remove(n, 0);
        std::size_t nremove = 0;
        std::optional<GhostCells> ghosts;  // every particle that is an outlet ghost at the time of asking
        auto ghost_cells = [&]() -> GhostCells& {
            if (!ghosts) {
                ghosts.emplace(GhostCells{spacing, {}});
                for (std::size_t j = 0; j < n; ++j)
                    if (p.kind[j] == ParticleKind::outlet) ghosts->insert(p.x[j], j);
            }
            return *ghosts;
        };
        for (std::size_t i = 0; i < n; ++i) {
            if (p.kind[i] == ParticleKind::fluid) {
                if (beyond_any(p.x[i])) {
                    p.kind[i] = ParticleKind::outlet;
                    if (ghosts) ghosts->insert(p.x[i], i);
                    const int k = face_axis(p.x[i]);
                    p.vhalf[i] = Vec<D>::Zero();
                    if (k >= 0) p.vhalf[i][k] = p.v[i][k];
                    ++counts.left;
                }
                continue;
            }
            if (p.kind[i] != ParticleKind::outlet) continue;
            if (inside(p.x[i])) {
                // the column's face, where the ghost came in (it moved along one axis only): the nearest outlet face
                double best = -1.0;
                Vec<D> out = Vec<D>::Zero();
                for (int k = 0; k < D; ++k)
                    for (int s = 0; s < 2; ++s) {
                        if (!open[k][s]) continue;
                        const double d = s ? box.hi[k] - p.x[i][k] : p.x[i][k] - box.lo[k];
                        if (best < 0.0 || d < best) {
                            best = d;
                            out = Vec<D>::Zero();
                            out[k] = s ? 1.0 : -1.0;
                        }
                    }
                const Vec<D> x = p.x[i] + depth() * out;
                const Vec<D> v = p.v[i], motion = p.vhalf[i];
                p.kind[i] = ParticleKind::fluid;
                p.origin[i] = 0;
                p.vhalf[i] = p.v[i];
                ++counts.entered;
                if (ghost_cells().any_within(p, x, 0.5 * spacing)) {
                    ++counts.not_refilled;
                    continue;
                }
                const double rho = p.rho[i], pr = p.p[i], e = p.e[i], h = p.h[i], c = p.c[i];
                const std::size_t k = p.append(x, v, ambient_mass(x), rho, pr, e, h, next_id++, ParticleKind::outlet, 0);
                p.c[k] = c;
                p.vhalf[k] = motion;
                ghost_cells().insert(x, k);
                continue;
            }
            if (distance_outside(p.x[i]) > depth()) {
                remove[i] = 1;
                ++nremove;
            }
        }
        // The compaction changes indices (Particles::generation: the lists are rebuilt); appends
        // extend the lists, and a change of kind keeps them valid, as every stage reads the kinds
        // afresh. A ghost beyond the buffer touches no fluid, so they are deleted in batches, not
        // one rebuild each: when they exceed 1/256 of the particles (a rule on the state, so a
        // restart repeats it).
        if (nremove * 256 > n) {
            remove.resize(p.size(), 0);
            p.compact(remove);
        }
        return counts;
    }
};

}  // namespace rsph
