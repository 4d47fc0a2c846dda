#include "cases/free_jet_run.hpp"

#include <chrono>
#include <limits>
#include <cmath>
#include <numbers>
#include <sstream>

#include "boundary/outlet_buffer.hpp"
#include "boundary/velocity_inlet.hpp"
#include "boundary/wall_states.hpp"
#include "cases/free_jet_case.hpp"
#include "cases/scheme_keys.hpp"
#include "driver/case_driver.hpp"

namespace rsph {

namespace {

// The summation density of a lattice differs from m/dx^3 by the kernel's lattice bias (2e-3 at
// h_factor 0.9 in 3D). Ghosts and inflow carry the density the sum gives, and every particle's e is
// set so that its pressure is exactly the prescribed one: a box at rest then stays at rest. Wall
// ghosts then mirror the balanced fluid.
template <class Context>
void balance_lattice_density(Context& ctx, const FreeJetSetup& setup) {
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
        p.e[i] = ctx.eos().internal_energy(p.rho[i], p.p[i]);
        p.c[i] = ctx.eos().sound_speed(p.rho[i], p.p[i]);
    }
    ctx.stage_ghost_states();  // from the balanced fluid (prepare() set them before the balance)
}

// The free jet as the case driver runs it: the lattice of make_free_jet with the jet's boundary
// layer, composed of a velocity inlet in the nozzle (boundary/velocity_inlet.hpp), a no-slip
// adiabatic wall on the rest of the floor z = 0 (boundary/wall_states.hpp) and pressure outlets on
// the other faces (boundary/outlet_buffer.hpp); the jet-front distance at every output time
// (jet_front.csv) and the inflow counters.
template <class Kernel>
struct FreeJetCase {
    using Context = StepContext<3, Kernel>;
    static constexpr const char* name = "free_jet";
    FreeJetCase(const io::Params& p, FreeJetResult& r) : params(p), res(r) {}
    const io::Params& params;
    FreeJetResult& res;
    VelocityInlet<3> inlet;
    OutletBuffer<3> outlets;
    std::uint64_t next_id = 0;
    std::uint64_t removed = 0, entered = 0;  // removed: gas that left through the outlets
    std::uint64_t not_refilled = 0;  // entries whose refill ghost would have sat on another (outlet_buffer.hpp)
    std::ostringstream csv;

    const io::Schema& schema() const { return free_jet_schema(); }
    io::UnitSystem units() const { return io::UnitSystem::si(); }
    void set_up(Context& ctx) {
        ctx.body_acceleration = Vec<3>(0.0, 0.0, -res.setup.gravity);
        next_id = make_free_jet(res.setup, Kernel::support_factor, ctx.parts, ctx.box);
        const int layers = jet_ghost_layers(res.setup.h_factor, Kernel::support_factor);
        inlet.axis = 2;
        inlet.position = 0.0;
        inlet.spacing = res.setup.spacing;
        inlet.layers = layers;
        outlets.box = ctx.box;
        outlets.open = {{{true, true}, {true, true}, {false, true}}};  // all faces but the bottom
        outlets.spacing = res.setup.spacing;
        outlets.layers = layers;
        outlets.ambient_pressure = [s = res.setup](const Vec<3>& x) { return s.ambient_p_at(x[2]); };
        outlets.ambient_mass = [s = res.setup](const Vec<3>& x) { return s.ambient_rho_at(x[2]) * std::pow(s.spacing, 3); };
        // walls first: the outlet ghosts next to the floor read none of them
        ctx.ghost_states = [this, &ctx](Particles<3>& p, const NeighbourCandidates& cand) {
            mirror_wall_states<3, Kernel>(p, ctx.box, cand, ctx.eos(), ctx.body_acceleration);
            outlets.template states<Kernel>(p, ctx.box, cand, ctx.scheme.gamma, [&ctx] { ctx.share_states(); });
        };
        res.max_particles = ctx.parts.size();
        ctx.boundaries = [this](Particles<3>& p) {
            const std::size_t n = p.size();
            for (std::size_t i = 0; i < n; ++i)
                if (!inlet.admit(p, i, next_id)) reflect_off_wall(p, i, 2, 0.0);  // the floor, and back into the nozzle
            const auto counts = outlets.exchange(p, next_id);
            removed += counts.left;
            entered += counts.entered;
            not_refilled += counts.not_refilled;
            res.max_particles = std::max(res.max_particles, p.size());
        };
        // The wall's reflection keeps the lists' skin valid (boundary/wall_states.hpp). Injected
        // particles extend the lists; removal changes Particles::generation, which rebuilds them.
        ctx.boundaries_move_particles = false;
        csv << "time,jet_front,momentum_estimate,jet_mass,particles\n";
    }
    void initialise(Context& ctx) { balance_lattice_density(ctx, res.setup); }
    void save(nlohmann::json& meta) const {
        meta["next_id"] = next_id;
        meta["injected"] = inlet.injected;
        meta["removed"] = removed;
        meta["entered"] = entered;
        meta["not_refilled"] = not_refilled;
        meta["max_particles"] = res.max_particles;
        meta["csv"] = csv.str();
        meta["front"] = nlohmann::json::array();
        for (const auto& f : res.front) meta["front"].push_back({f.time, f.front, f.estimate, f.jet_mass, f.particles});
    }
    void restore(const io::CheckpointHeader& h) {
        next_id = h.count("next_id");
        inlet.injected = h.count("injected");
        removed = h.count("removed");
        entered = h.count("entered");
        not_refilled = h.count("not_refilled");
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
        res.injected = inlet.injected;
        res.removed = removed;
        res.entered = entered;
        res.not_refilled = not_refilled;
        const double m_jet = res.setup.jet_rho() * std::pow(res.setup.spacing, 3);
        res.inlet_mass_flux = res.time > 0.0 ? static_cast<double>(inlet.injected) * m_jet / res.time : 0.0;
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
    res.failure = with_kernel<3>(kernel_of(params), [&]<class Kernel>() {
                      FreeJetCase<Kernel> c(params, res);
                      StepContext<3, Kernel> ctx;
                      return drive_case(c, ctx, params, opt);
                  }).failure;
    return res;
}

}  // namespace rsph
