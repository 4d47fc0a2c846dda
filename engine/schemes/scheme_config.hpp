#pragma once
// The switches that select a scheme and its parameters (case keys `scheme`, `riemann`, `sph.*`,
// `gsph.*`, `rsph.*`, `integrator`). Their values come only from the keys (make_context(),
// cases/scheme_keys.hpp); the schema holds the defaults.
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/unset.hpp"
#include "riemann/sequence.hpp"
#include "riemann/solver.hpp"

namespace rsph {

enum class SchemeKind { sph, gsph, rsph };
enum class Integrator { euler, symplectic_euler, time_centred };

inline std::optional<SchemeKind> parse_scheme_kind(std::string_view s) {
    if (s == "sph") return SchemeKind::sph;
    if (s == "gsph") return SchemeKind::gsph;
    if (s == "rsph") return SchemeKind::rsph;
    return std::nullopt;
}
inline std::string_view to_string(SchemeKind k) {
    switch (k) {
        case SchemeKind::sph: return "sph";
        case SchemeKind::gsph: return "gsph";
        case SchemeKind::rsph: return "rsph";
    }
    return "?";
}
inline std::optional<Integrator> parse_integrator(std::string_view s) {
    if (s == "euler") return Integrator::euler;
    if (s == "symplectic_euler") return Integrator::symplectic_euler;
    if (s == "time_centred") return Integrator::time_centred;
    return std::nullopt;
}

enum class SphEnergyForm { symmetric, own_pressure };

struct SphParams {
    double alpha = unset_parameter;  // eq. (17)
    double beta = unset_parameter;
    double eta = unset_parameter;    // eq. (18)
    SphEnergyForm energy_form = SphEnergyForm::symmetric;  // eq. (11); see schemes/sph.hpp
};

struct GsphParams {
    int order = 0;  // 1: piecewise constant states, 2: piecewise linear (Inutsuka 2002)
};

struct RsphParams {
    riemann::SequenceKind sequence = riemann::SequenceKind::van_der_corput;
    std::uint64_t seed = 0;
    double sample_range = unset_parameter;  // w: epsilon in [-w, w]
};

struct SchemeConfig {
    SchemeKind kind = SchemeKind::rsph;
    riemann::SolverKind solver = riemann::SolverKind::hllc;
    Integrator integrator = Integrator::time_centred;
    double gamma = unset_parameter;  // of the ideal gas (StepContext::eos())
    SphParams sph;
    GsphParams gsph;
    RsphParams rsph;
    // Every kernel gradient of the pair forces (and of GSPH order 2's slopes) is multiplied by
    // this: 1 for `kernel_gradient: plain`, the inverse of the kernel's lattice gradient ratio for
    // `calibrated` (kernels/lattice_ratios.hpp), so that the discrete gradient of a linear field
    // on a uniform lattice is exact.
    double gradient_scale = unset_parameter;
};

}  // namespace rsph
