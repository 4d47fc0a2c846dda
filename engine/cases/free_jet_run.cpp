#include "cases/free_jet_run.hpp"

#include <chrono>
#include <limits>
#include <cmath>
#include <numbers>
#include <sstream>

#include "boundary/jet_boundaries.hpp"
#include "cases/free_jet_case.hpp"
#include "driver/case_driver.hpp"

namespace rsph {

namespace {

// The summation density of a lattice differs from m/dx^3 by the kernel's lattice bias (2e-3 at
// h_factor 0.9 in 3D). Ghosts and inflow carry the density the sum gives, and every particle's e is
// set so that its pressure is exactly the prescribed one: a box at rest then stays at rest. Wall
// ghosts then mirror the balanced fluid.
void balance_lattice_density(StepContext<3>& ctx, const FreeJetSetup& setup) {
    ctx.prepare();
    auto& p = ctx.parts;
    std::size_t centre = p.size();
    double best = std::numeric_limits<double>::infinity();
    const Vec<3> mid = 0.5 * (ctx.box.lo + ctx.box.hi);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid) continue;
        const double d = (p.x[i] - mid).squaredNorm();
        if (d < best) best = d, centre = i;
    }
    if (centre == p.size()) return;
    const double scale = p.rho[centre] / (p.m[centre] / std::pow(setup.spacing, 3));  // m varies with z under gravity
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != ParticleKind::fluid) {
            p.rho[i] *= scale;
            p.h[i] = p.h[centre];
        }
        p.p[i] = p.kind[i] == ParticleKind::inlet ? setup.jet_p : setup.ambient_p_at(p.x[i][2]);
        p.e[i] = ctx.eos.internal_energy(p.rho[i], p.p[i]);
        p.c[i] = ctx.eos.sound_speed(p.rho[i], p.p[i]);
    }
    ctx.stage_ghost_states();  // from the balanced fluid (prepare() set them before the balance)
}

// The free jet as the case driver runs it: the lattice of make_free_jet with the jet's boundary
// layer (inlet, no-slip wall at z = 0, pressure outlets on the other faces), the jet-front
// distance at every output time (jet_front.csv) and the inflow counters.
struct FreeJetCase {
    using Context = StepContext<3>;
    static constexpr const char* name = "free_jet";
    FreeJetCase(const io::Params& p, FreeJetResult& r) : params(p), res(r) {}
    const io::Params& params;
    FreeJetResult& res;
    JetBoundaries bc;
    std::ostringstream csv;

    const io::Schema& schema() const { return free_jet_schema(); }
    io::UnitSystem units() const { return io::UnitSystem::si(); }
    void set_up(Context& ctx) {
        ctx.body_acceleration = Vec<3>(0.0, 0.0, -res.setup.gravity);
        ctx.walls = true;
        bc.next_id = make_free_jet(res.setup, Context::kernel::support_factor, ctx.parts, ctx.box);
        bc.spacing = res.setup.spacing;
        bc.layers = jet_ghost_layers(res.setup.h_factor, Context::kernel::support_factor);
        bc.outlets.box = ctx.box;
        bc.outlets.open = {{{true, true}, {true, true}, {false, true}}};  // all faces but the bottom
        bc.outlets.spacing = bc.spacing;
        bc.outlets.layers = bc.layers;
        bc.outlets.ambient_pressure = [s = res.setup](const Vec<3>& x) { return s.ambient_p_at(x[2]); };
        bc.outlets.ambient_mass = [s = res.setup](const Vec<3>& x) { return s.ambient_rho_at(x[2]) * std::pow(s.spacing, 3); };
        ctx.ghost_states = [this, &ctx](Particles<3>& p, const NeighbourCandidates& cand) {
            bc.outlets.states<Context::kernel>(p, ctx.box, cand, ctx.eos.gamma);
        };
        res.max_particles = ctx.parts.size();
        ctx.boundaries = [this](Particles<3>& p) {
            bc(p);
            res.max_particles = std::max(res.max_particles, p.size());
        };
        // The wall reflects a particle that crossed z = 0 back to -z: closer to where it was before the
        // step than the step took it, so the neighbour lists' skin still covers it. Injected particles
        // extend the lists; removal changes Particles::generation, which rebuilds them.
        ctx.boundaries_move_particles = false;
        csv << "time,jet_front,momentum_estimate,jet_mass,particles\n";
    }
    void initialise(Context& ctx) { balance_lattice_density(ctx, res.setup); }
    void save(nlohmann::json& meta) const {
        meta["next_id"] = bc.next_id;
        meta["injected"] = bc.injected;
        meta["removed"] = bc.removed;
        meta["entered"] = bc.entered;
        meta["not_refilled"] = bc.not_refilled;
        meta["max_particles"] = res.max_particles;
        meta["csv"] = csv.str();
        meta["front"] = nlohmann::json::array();
        for (const auto& f : res.front) meta["front"].push_back({f.time, f.front, f.estimate, f.jet_mass, f.particles});
    }
    void restore(const io::CheckpointHeader& h) {
        bc.next_id = h.count("next_id");
        bc.injected = h.count("injected");
        bc.removed = h.count("removed");
        bc.entered = h.count("entered");
        bc.not_refilled = h.count("not_refilled");
        res.max_particles = h.count("max_particles");
        csv.str("");
        csv << h.string("csv");
        res.front = h.read("front", [](const nlohmann::json& a) {
            std::vector<JetFrontSample> front;
            for (const auto& f : a)
                front.push_back({f.at(0).get<double>(), f.at(1).get<double>(), f.at(2).get<double>(),
                                 f.at(3).get<double>(), f.at(4).get<std::size_t>()});
            return front;
        });
    }
    void on_output(Context& c, io::RunOutput* out) {
        const JetFrontSample f{c.time, jet_front_distance(c.parts), res.setup.head_speed_estimate() * c.time,
                               jet_mass(c.parts), c.parts.size()};
        res.front.push_back(f);
        csv << f.time << ',' << f.front << ',' << f.estimate << ',' << f.jet_mass << ',' << f.particles << '\n';
        if (out) io::write_text_atomic(out->dir() / "jet_front.csv", csv.str());
    }
    void finish(Context& ctx, const RunEnd& end) {
        res.steps = end.steps;
        res.time = end.time;
        res.wall_seconds = end.wall_seconds;
        res.wall_seconds_before = end.wall_seconds_before;
        res.updates_per_second = end.updates_per_second;
        res.injected = bc.injected;
        res.removed = bc.removed;
        res.entered = bc.entered;
        res.not_refilled = bc.not_refilled;
        const double m_jet = res.setup.jet_rho() * std::pow(res.setup.spacing, 3);
        res.inlet_mass_flux = res.time > 0.0 ? static_cast<double>(bc.injected) * m_jet / res.time : 0.0;
        res.timers = ctx.timers;
        res.final_state = std::move(ctx.parts);
    }
    void write_final(const std::filesystem::path&) const {}
    void summarise(nlohmann::json& j, const RunEnd&) const {
        const FreeJetResult& r = res;
        std::size_t fluid = 0;
        for (auto k : r.final_state.kind) fluid += k == ParticleKind::fluid;
        j["particles"] = {{"max", r.max_particles}, {"final", r.final_state.size()}, {"final_fluid", fluid},
                          {"injected", r.injected}, {"removed", r.removed}, {"entered", r.entered},
                          {"not_refilled", r.not_refilled}};
        const double area = std::numbers::pi * r.setup.nozzle_radius * r.setup.nozzle_radius;
        j["inlet_mass_flux"] = {{"measured", r.inlet_mass_flux},
                                {"rho_v_pi_r2", r.setup.jet_rho() * r.setup.nozzle_speed * area}};
        j["head_speed_estimate"] = r.setup.head_speed_estimate();
        nlohmann::json front = nlohmann::json::array();
        for (const auto& f : r.front)
            front.push_back({{"time", f.time}, {"front", f.front}, {"estimate", f.estimate}, {"jet_mass", f.jet_mass},
                             {"particles", f.particles}});
        j["jet_front"] = front;
    }
};

}  // namespace

FreeJetResult run_free_jet(const io::Params& params, const FreeJetOptions& opt) {
    FreeJetResult res;
    res.setup = free_jet_from_params(params);
    FreeJetCase c(params, res);
    StepContext<3> ctx;
    res.failure = drive_case(c, ctx, params, opt).failure;
    return res;
}

}  // namespace rsph
