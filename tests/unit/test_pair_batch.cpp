// The batched pair evaluation of the pair-force stage (stages/pair_batch.hpp) gives every pair
// bitwise the numbers of a scalar reference (pair_reference.hpp), for every scheme and
// Riemann solver, on pairs with jumps of many decades in density and pressure, in 1, 2 and 3D.
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/box.hpp"
#include "core/particles.hpp"
#include "kernels/gaussian.hpp"
#include "neighbours/candidates.hpp"
#include "stages/pair_batch.hpp"
#include "stages/pair_forces.hpp"
#include "pair_reference.hpp"

using namespace rsph;

namespace {

struct Variant {
    std::string name;
    SchemeConfig cfg;
};

std::vector<Variant> variants() {
    std::vector<Variant> out;
    auto add = [&](std::string name, SchemeKind kind, riemann::SolverKind solver, int order = 1,
                   SphEnergyForm form = SphEnergyForm::symmetric) {
        SchemeConfig c = scheme_from_params(shared_params());
        c.gradient_scale = 1.0;
        c.kind = kind;
        c.solver = solver;
        c.gsph.order = order;
        c.sph.energy_form = form;
        c.sph.alpha = 0.7;
        c.sph.beta = 1.3;
        out.push_back({std::move(name), c});
    };
    using riemann::SolverKind;
    add("sph", SchemeKind::sph, SolverKind::hllc);
    add("sph own_pressure", SchemeKind::sph, SolverKind::hllc, 1, SphEnergyForm::own_pressure);
    for (auto [sname, solver] : {std::pair{"hllc", SolverKind::hllc}, std::pair{"roe", SolverKind::roe},
                                 std::pair{"exact", SolverKind::exact}}) {
        add(std::string("gsph1 ") + sname, SchemeKind::gsph, solver);
        add(std::string("gsph2 ") + sname, SchemeKind::gsph, solver, 2);
        add(std::string("rsph ") + sname, SchemeKind::rsph, solver);
    }
    return out;
}

template <int D>
void check_dimension() {
    std::mt19937_64 rng(1234 + D);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const std::size_t n = 64;
    Particles<D> parts;
    parts.resize(n);
    PrimitiveGradients<D> grad;
    grad.rho.resize(n);
    grad.p.resize(n);
    grad.v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < D; ++k) {
            parts.x[i][k] = uni(rng);
            parts.v[i][k] = 4.0 * uni(rng) - 2.0;
        }
        parts.m[i] = 0.01;
        parts.rho[i] = std::pow(10.0, 4.0 * uni(rng) - 2.0);  // 4 decades
        parts.p[i] = std::pow(10.0, 6.0 * uni(rng) - 3.0);    // 6 decades
        parts.h[i] = 0.1 + 0.3 * uni(rng);
        parts.c[i] = std::sqrt(1.4 * parts.p[i] / parts.rho[i]);
        parts.id[i] = i;
        parts.kind[i] = ParticleKind::fluid;
        for (int k = 0; k < D; ++k) {
            grad.rho[i][k] = 10.0 * uni(rng) - 5.0;
            grad.p[i][k] = 10.0 * uni(rng) - 5.0;
            for (int l = 0; l < D; ++l) grad.v[i](k, l) = 10.0 * uni(rng) - 5.0;
        }
    }
    Box<D> box;
    const NeighbourCandidates nb;
    const double dt = 1e-3;
    for (const Variant& var : variants()) {
        for (double eps : {-0.55, 0.0, 0.31}) {
            CAPTURE(var.name);
            CAPTURE(eps);
            PairForceWork<D> work;
            const PairForces<D, GaussianKernel<D>> forces(parts, box, nb, var.cfg, dt, eps, Vec<D>::Zero(), work, &grad);
            // the scalar function from the unpacked per-particle inputs
            std::vector<riemann::WaveInputs> wave_inputs;
            std::vector<KernelTerm> kernel_terms;
            test::compute_wave_inputs(parts, var.cfg.gamma, wave_inputs);
            test::compute_kernel_terms<D, GaussianKernel<D>>(parts, kernel_terms, 1.0);
            const riemann::WaveInputs* waves = pair_states_are_particle_states(var.cfg) ? wave_inputs.data() : nullptr;
            const KernelTerm* terms = var.cfg.kind == SchemeKind::sph ? nullptr : kernel_terms.data();
            PairBatch batch;
            std::vector<test::PairInteraction<D>> expected;
            batch.reserve(n * n);
            for (std::uint32_t b = 0; b < n; ++b)
                for (std::uint32_t a = b + 1; a < n; ++a) {
                    const Vec<D> dx = parts.x[a] - parts.x[b];
                    const double r = dx.norm();
                    expected.push_back(test::pair_interaction<D, GaussianKernel<D>>(parts, var.cfg, dt, eps, b, a, dx, r,
                                                                               waves, terms, &grad));
                    forces.gather_row(batch, batch.rows++, b, a, dx / r, dx, r);
                }
            evaluate_pair_batch<GaussianKernel<D>>(batch, var.cfg, dt, eps);
            std::size_t mismatches = 0, nonzero = 0;
            for (std::size_t k = 0; k < expected.size(); ++k) {
                const auto& e = expected[k];
                mismatches += !(batch.coef[k] == e.coef && batch.ustar[k] == e.ustar &&
                                batch.viscosity[k] == e.viscosity && batch.dw[k] == e.dw);
                nonzero += batch.coef[k] != 0.0;
            }
            CHECK(mismatches == 0);
            CHECK(nonzero > expected.size() / 4);  // the pairs do interact
        }
    }
}

}  // namespace

TEST_CASE("pair batch: bitwise the scalar reference, every scheme and solver, 1D") { check_dimension<1>(); }
TEST_CASE("pair batch: bitwise the scalar reference, every scheme and solver, 2D") { check_dimension<2>(); }
TEST_CASE("pair batch: bitwise the scalar reference, every scheme and solver, 3D") { check_dimension<3>(); }
