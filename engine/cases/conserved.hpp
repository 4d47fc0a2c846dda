#pragma once
// Conserved totals of the fluid particles: mass, momentum, total energy sum m (e + v^2/2).
// Summed in index order, so the numbers do not depend on the thread count.
#include <array>

#include <nlohmann/json.hpp>

#include "core/particles.hpp"

namespace rsph {

struct ConservedTotals {
    double mass = 0.0;
    std::array<double, 3> momentum{};
    double energy = 0.0;
    double kinetic = 0.0;

    nlohmann::json to_json() const {
        return {{"mass", mass}, {"momentum", momentum}, {"energy", energy}, {"kinetic_energy", kinetic}};
    }
    static ConservedTotals from_json(const nlohmann::json& j) {
        ConservedTotals t;
        t.mass = j.at("mass").get<double>();
        t.momentum = j.at("momentum").get<std::array<double, 3>>();
        t.energy = j.at("energy").get<double>();
        t.kinetic = j.at("kinetic_energy").get<double>();
        return t;
    }
};

template <int D>
ConservedTotals conserved_totals(const Particles<D>& p) {
    ConservedTotals t;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid) continue;
        t.mass += p.m[i];
        for (int k = 0; k < D; ++k) t.momentum[k] += p.m[i] * p.v[i][k];
        const double ke = 0.5 * p.m[i] * p.v[i].squaredNorm();
        t.kinetic += ke;
        t.energy += p.m[i] * p.e[i] + ke;
    }
    return t;
}

}  // namespace rsph
