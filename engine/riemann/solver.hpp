#pragma once
// Run-time choice of Riemann solver: GSPH takes the star state, RSPH samples the solution at
// xi = x/t (paper sec. 3.2).
#include <optional>
#include <string_view>

#include "riemann/exact.hpp"
#include "riemann/hllc.hpp"
#include "riemann/primitive.hpp"
#include "riemann/roe.hpp"

namespace rsph::riemann {

enum class SolverKind { hllc, roe, exact };

// Accepts exactly the names to_string() gives ("hllc", "roe", "exact").
inline std::optional<SolverKind> parse_solver_kind(std::string_view name) {
    if (name == "hllc") return SolverKind::hllc;
    if (name == "roe") return SolverKind::roe;
    if (name == "exact") return SolverKind::exact;
    return std::nullopt;
}

inline std::string_view to_string(SolverKind kind) {
    switch (kind) {
        case SolverKind::hllc: return "hllc";
        case SolverKind::roe: return "roe";
        case SolverKind::exact: return "exact";
    }
    return "unknown";
}

inline StarState star_state(SolverKind kind, const Primitive& L, const Primitive& R, double gamma) {
    switch (kind) {
        case SolverKind::hllc: return HllcSolution(L, R, gamma).star();
        case SolverKind::roe: return RoeSolution(L, R, gamma).star();
        case SolverKind::exact: return ExactSolution(L, R, gamma).star();
    }
    return HllcSolution(L, R, gamma).star();  // unreachable for valid enumerators
}

inline Primitive sample_solution(SolverKind kind, const Primitive& L, const Primitive& R, double gamma, double xi) {
    switch (kind) {
        case SolverKind::hllc: return HllcSolution(L, R, gamma).sample(xi);
        case SolverKind::roe: return RoeSolution(L, R, gamma).sample(xi);
        case SolverKind::exact: return ExactSolution(L, R, gamma).sample(xi);
    }
    return HllcSolution(L, R, gamma).sample(xi);  // unreachable for valid enumerators
}

// The same with the per-state wave inputs precomputed: HLLC uses them (bitwise the same result),
// the other solvers do not need them.
inline StarState star_state(SolverKind kind, const Primitive& L, const Primitive& R, const WaveInputs& wl,
                            const WaveInputs& wr, double gamma) {
    if (kind == SolverKind::hllc) return HllcSolution(L, R, wl, wr, gamma).star();
    return star_state(kind, L, R, gamma);
}

// Pressure and velocity of the solution at xi, with precomputed wave inputs.
inline StarState sample_pu(SolverKind kind, const Primitive& L, const Primitive& R, const WaveInputs& wl,
                           const WaveInputs& wr, double gamma, double xi) {
    if (kind == SolverKind::hllc) return HllcSolution(L, R, wl, wr, gamma).sample_pu(xi);
    const Primitive w = sample_solution(kind, L, R, gamma, xi);
    return {w.p, w.u};
}

}  // namespace rsph::riemann
