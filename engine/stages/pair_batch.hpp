#pragma once
// The pairs one particle evaluates in the pair-force stage, gathered into columns (one array per
// input, one row per pair, in canonical order: left = b = lower ID, right = a) and evaluated in
// one loop with no indirection and no branch, which the compiler vectorises (two pairs per SSE2
// instruction, four in the AVX2 clone: core/vector_clones.hpp). Each row is one call of the
// scheme's pair function (schemes/: sph_pair, gsph_pair, gsph2_pair, rsph_pair); batching only
// lets the divisions, square roots and exponentials of independent pairs overlap in the pipeline
// instead of waiting on each other (one HLLC solve is a chain of four divisions and a root).
//
// Vectorised: SPH, and GSPH/RSPH with the HLLC solver (orders 1 and 2). The Roe and exact
// solvers take the same path, with the solver chosen per row, and run scalar.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "core/vector_clones.hpp"
#include "riemann/primitive.hpp"
#include "riemann/solver.hpp"
#include "schemes/gsph.hpp"
#include "schemes/rsph.hpp"
#include "schemes/scheme_config.hpp"
#include "schemes/sph.hpp"

namespace rsph {

// sqrt(rho), c^2, c per particle (riemann::WaveInputs) and grad W(h)/rho^2's factors (KernelTerm)
// are precomputed per particle by the pair-force stage; GSPH order 2 brings the slopes along the
// pair axis instead of the wave inputs.
struct PairBatch {
    using Column = std::vector<double>;
    using Sides = std::array<Column, 2>;  // [0]: left (b), [1]: right (a)

    std::size_t rows = 0;
    Column r;                 // |x_a - x_b|
    Column vx;                // (v_a - v_b) . (x_a - x_b) (SPH)
    Sides rho, u, p;          // states along the axis (u: SPH leaves it unset)
    Sides c, h;               // sound speed, smoothing length (SPH; c also the wave input)
    Sides sqrt_rho, c2;       // the other wave inputs (GSPH order 1, RSPH)
    Sides slope_rho, slope_u, slope_p;  // along the axis (GSPH order 2)
    Sides inv_h, k;           // KernelTerm (GSPH, RSPH)
    Column coef, ustar, viscosity, dw;  // results: PairValue (schemes/pair_value.hpp)

    // Room for n rows, the old ones kept; rows = 0 again for the next particle is the caller's.
    void reserve(std::size_t n) {
        if (r.size() >= n) return;
        const std::size_t cap = n + n / 2;
        for_each_column([cap](Column& col) { col.resize(cap); });
    }

    template <class F>
    void for_each_column(F&& f) {
        f(r); f(vx); f(coef); f(ustar); f(viscosity); f(dw);
        for (int s = 0; s < 2; ++s) {
            f(rho[s]); f(u[s]); f(p[s]); f(c[s]); f(h[s]); f(sqrt_rho[s]); f(c2[s]);
            f(slope_rho[s]); f(slope_u[s]); f(slope_p[s]); f(inv_h[s]); f(k[s]);
        }
    }
};

namespace detail {

// The loop over rows; `row(k)` computes and stores row k. ivdep: the rows are independent and the
// columns are distinct arrays, which the compiler cannot prove on its own.
template <class Row>
inline void for_each_row(std::size_t n, Row&& row) {
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) row(k);
}

// The loop over rows storing `pair(k)`, row k's PairValue.
template <class Pair>
inline void store_rows(PairBatch& B, Pair&& pair) {
    double *coef = B.coef.data(), *ustar = B.ustar.data(), *visc = B.viscosity.data(), *dw = B.dw.data();
    for_each_row(B.rows, [&](std::size_t k) {
        const PairValue v = pair(k);
        coef[k] = v.coef;
        ustar[k] = v.ustar;
        visc[k] = v.viscosity;
        dw[k] = v.dw;
    });
}

// The row loops are functions of their own (noinline) with everything they call inlined
// (flatten): a call left in the loop, which the inliner's size limits leave in a large
// translation unit, stops the vectoriser.
// prm by value: a load through a reference under the viscosity's branch might trap, so the
// compiler would not turn that branch into a select.
template <class Kernel>
[[gnu::noinline, gnu::flatten, RSPH_VECTOR_CLONES]] void evaluate_sph_rows(PairBatch& B, const SphParams prm, const double gradient_scale) {
    const double* r = B.r.data();
    const double* vx = B.vx.data();
    const double *rho0 = B.rho[0].data(), *rho1 = B.rho[1].data(), *p0 = B.p[0].data(), *p1 = B.p[1].data();
    const double *c0 = B.c[0].data(), *c1 = B.c[1].data(), *h0 = B.h[0].data(), *h1 = B.h[1].data();
    store_rows(B, [&](std::size_t k) {
        return sph_pair<Kernel>({rho1[k], p1[k], c1[k], h1[k]}, {rho0[k], p0[k], c0[k], h0[k]}, vx[k], r[k], prm,
                                gradient_scale);
    });
}

// GSPH/RSPH: `pair(L, R, kl, kr, k)` is the scheme's pair function of row k's axis states and
// kernel factors.
template <class Pair>
[[gnu::noinline, gnu::flatten, RSPH_VECTOR_CLONES]] void evaluate_riemann_rows(PairBatch& B, Pair&& pair) {
    const double *rho0 = B.rho[0].data(), *rho1 = B.rho[1].data(), *u0 = B.u[0].data(), *u1 = B.u[1].data();
    const double *p0 = B.p[0].data(), *p1 = B.p[1].data();
    const double *ih0 = B.inv_h[0].data(), *ih1 = B.inv_h[1].data(), *k0 = B.k[0].data(), *k1 = B.k[1].data();
    store_rows(B, [&](std::size_t k) {
        return pair(riemann::Primitive{rho0[k], u0[k], p0[k]}, riemann::Primitive{rho1[k], u1[k], p1[k]},
                    KernelTerm{ih0[k], k0[k]}, KernelTerm{ih1[k], k1[k]}, k);
    });
}

// Hllc: the solver is HLLC, known at compile time, so its code is inlined into the row loop.
template <class Kernel, bool Hllc>
void evaluate_riemann_rows(PairBatch& B, const SchemeConfig& cfg, double dt, double eps) {
    const double gamma = cfg.gamma;
    // A constant inside the row loops when Hllc (a captured variable would be read at run time).
    const auto solver_of = [s = cfg.solver] { return Hllc ? riemann::SolverKind::hllc : s; };
    const double* r = B.r.data();
    const double *sr0 = B.sqrt_rho[0].data(), *sr1 = B.sqrt_rho[1].data(), *c20 = B.c2[0].data(),
                 *c21 = B.c2[1].data(), *c0 = B.c[0].data(), *c1 = B.c[1].data();
    using riemann::Primitive;
    if (cfg.kind == SchemeKind::gsph && cfg.gsph.order == 2) {
        const double *sd0 = B.slope_rho[0].data(), *sd1 = B.slope_rho[1].data(), *su0 = B.slope_u[0].data(),
                     *su1 = B.slope_u[1].data(), *sp0 = B.slope_p[0].data(), *sp1 = B.slope_p[1].data();
        evaluate_riemann_rows(B, [&](Primitive L, Primitive R, KernelTerm kl, KernelTerm kr, std::size_t k) {
            return gsph2_pair<Kernel>(L, R, {sd0[k], su0[k], sp0[k]}, {sd1[k], su1[k], sp1[k]}, kl, kr, r[k], gamma,
                                      solver_of());
        });
    } else if (cfg.kind == SchemeKind::gsph) {
        evaluate_riemann_rows(B, [&](Primitive L, Primitive R, KernelTerm kl, KernelTerm kr, std::size_t k) {
            return gsph_pair<Kernel>(L, R, {sr0[k], c20[k], c0[k]}, {sr1[k], c21[k], c1[k]}, kl, kr, r[k], gamma,
                                     solver_of());
        });
    } else {
        evaluate_riemann_rows(B, [&](Primitive L, Primitive R, KernelTerm kl, KernelTerm kr, std::size_t k) {
            return rsph_pair<Kernel>(L, R, {sr0[k], c20[k], c0[k]}, {sr1[k], c21[k], c1[k]}, kl, kr, r[k], gamma,
                                     solver_of(), dt, eps);
        });
    }
}

}  // namespace detail

// Evaluates rows [0, B.rows) of the batch into coef, ustar, viscosity and dw.
template <class Kernel>
void evaluate_pair_batch(PairBatch& B, const SchemeConfig& cfg, double dt, double eps) {
    if (cfg.kind == SchemeKind::sph) {
        detail::evaluate_sph_rows<Kernel>(B, cfg.sph, cfg.gradient_scale);
    } else if (cfg.solver == riemann::SolverKind::hllc) {
        detail::evaluate_riemann_rows<Kernel, true>(B, cfg, dt, eps);
    } else {
        detail::evaluate_riemann_rows<Kernel, false>(B, cfg, dt, eps);
    }
}

}  // namespace rsph
