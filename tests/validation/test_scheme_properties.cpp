// Properties the schemes promise: conservation to round-off in a closed (periodic) tube,
// Galilean invariance, bitwise-identical results for 1 and 2 threads, and the paper's findings
// on Test 1 (a sharper shock than GSPH order 1 and SPH alpha = 1, no pressure wiggle at the contact).
#include <doctest/doctest.h>

#include "cases/scheme_keys.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <random>

#include <tbb/global_control.h>

#include "graph/step_context.hpp"
#include "graph/step_graph.hpp"
#include "riemann/exact.hpp"
#include "records.hpp"
#include "run_case.hpp"

using rsph::test::run_case;

namespace {

const std::vector<std::vector<std::string>> all_schemes = {
    {"scheme=rsph"}, {"scheme=sph"}, {"scheme=gsph", "gsph.order=1"}, {"scheme=gsph", "gsph.order=2"},
    {"scheme=rsph", "riemann=exact"}, {"scheme=gsph", "riemann=roe"}};

struct LatticeRun {
    rsph::SchemeKind kind;
    int threads;
    int steps;
    bool reuse = true;
    std::size_t pair_block = rsph::pair_block_size;
};

// An 11^3 jittered periodic lattice with a density jump and random velocities (GSPH order 2).
rsph::Particles<3> run_lattice(const LatticeRun& c, std::size_t* rebuilds = nullptr) {
    tbb::global_control g(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(c.threads));
    auto ctx = rsph::make_context<3>(rsph::shared_params({"kernel_gradient=plain", "cfl=0.3"}));
    const int n = 11;
    ctx.box.hi = rsph::Vec<3>::Constant(n);
    ctx.box.periodic = {true, true, true};
    ctx.scheme.kind = c.kind;
    ctx.scheme.gsph.order = 2;
    ctx.reuse_neighbours = c.reuse;
    ctx.pair_block = c.pair_block;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> j(-0.15, 0.15);
    std::uint64_t id = 0;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
            for (int k = 0; k < n; ++k) {
                const double rho = a < n / 2 ? 1.0 : 0.5;
                ctx.parts.append(rsph::Vec<3>(a + 0.5 + j(rng), b + 0.5 + j(rng), k + 0.5 + j(rng)),
                                 rsph::Vec<3>(j(rng), j(rng), j(rng)), rho, rho, 1.0, 2.5 / rho,
                                 ctx.density.h_factor, 1000 - id++, rsph::ParticleKind::fluid);
            }
    rsph::StepGraph<rsph::StepContext<3>> graph(ctx);
    for (int s = 0; s < c.steps; ++s) {
        ctx.dt_limit = 1.0;
        graph.run_step();
    }
    if (rebuilds) *rebuilds = ctx.timers.neighbour_rebuilds;
    return ctx.parts;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + " ";
    return s;
}

// Particles sorted by x (fluid only): (x, rho, p).
struct Profile {
    std::vector<double> x, rho, p;
};
Profile profile(const rsph::Particles<1>& p) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == rsph::ParticleKind::fluid) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return p.x[a][0] < p.x[b][0]; });
    Profile pr;
    for (auto i : idx) {
        pr.x.push_back(p.x[i][0]);
        pr.rho.push_back(p.rho[i]);
        pr.p.push_back(p.p[i]);
    }
    return pr;
}

// Width of the shock's 10%-90% density rise, in units of the pre-shock particle spacing.
double shock_width(const Profile& pr, double rho_post, double rho_pre, double x_shock, double dx_pre) {
    const double hi = rho_pre + 0.9 * (rho_post - rho_pre), lo = rho_pre + 0.1 * (rho_post - rho_pre);
    auto crossing = [&](double level) {
        for (std::size_t k = pr.x.size() - 1; k > 0; --k) {
            if (std::abs(pr.x[k] - x_shock) > 0.1) continue;
            if (pr.rho[k - 1] >= level && pr.rho[k] < level)
                return pr.x[k - 1] + (level - pr.rho[k - 1]) * (pr.x[k] - pr.x[k - 1]) / (pr.rho[k] - pr.rho[k - 1]);
        }
        return std::nan("");
    };
    return (crossing(lo) - crossing(hi)) / dx_pre;
}

// Largest |p - p*| / p* over the particles within `half` of the contact.
double contact_wiggle(const Profile& pr, double p_star, double x_contact, double half) {
    double w = 0.0;
    for (std::size_t k = 0; k < pr.x.size(); ++k)
        if (std::abs(pr.x[k] - x_contact) < half) w = std::max(w, std::abs(pr.p[k] - p_star) / p_star);
    return w;
}

}  // namespace

TEST_CASE("periodic tube: mass, momentum and energy conserved to round-off") {
    for (const auto& sets : all_schemes) {
        auto s = sets;
        s.insert(s.end(), {"boundary=periodic", "t_end=0.1"});
        CAPTURE(join(s));
        const auto r = run_case("shock_tube_test1.yaml", s);
        REQUIRE(r.failure.empty());
        CHECK(r.end.mass == r.start.mass);
        // momentum starts at zero: compare with the momentum scale sum m|v|
        double scale = 0.0;
        for (std::size_t i = 0; i < r.final_state.size(); ++i) scale += r.final_state.m[i] * std::abs(r.final_state.v[i][0]);
        REQUIRE(scale > 0.1);
        MESSAGE(join(s) << "momentum drift " << r.end.momentum[0] / scale << ", energy drift "
                        << (r.end.energy - r.start.energy) / r.start.energy);
        CHECK(std::abs(r.end.momentum[0]) < 1e-13 * scale);
        if (sets[0] != "scheme=sph")  // eq. (25) time-centred update: exact energy balance
            CHECK(std::abs(r.end.energy - r.start.energy) < 1e-13 * r.start.energy);
        else  // forward Euler: energy error of O(dt) only
            CHECK(std::abs(r.end.energy - r.start.energy) < 2e-3 * r.start.energy);
    }
}

TEST_CASE("Galilean invariance: a uniform boost only translates the solution") {
    const double U = 3.0;
    for (const auto& sets : all_schemes) {
        CAPTURE(join(sets));
        auto boosted = sets;
        boosted.insert(boosted.end(), {"left.v=3", "right.v=3"});
        const auto a = run_case("shock_tube_test1.yaml", sets);
        const auto b = run_case("shock_tube_test1.yaml", boosted);
        REQUIRE(a.failure.empty());
        REQUIRE(b.failure.empty());
        REQUIRE(a.steps == b.steps);
        REQUIRE(a.final_state.size() == b.final_state.size());
        // particles are matched by id: the spatial sort may order the two runs differently
        std::map<std::uint64_t, std::size_t> where;
        for (std::size_t j = 0; j < b.final_state.size(); ++j) where[b.final_state.id[j]] = j;
        double dx = 0, dv = 0, drho = 0, de = 0;
        for (std::size_t i = 0; i < a.final_state.size(); ++i) {
            if (a.final_state.kind[i] != rsph::ParticleKind::fluid) continue;
            const std::size_t j = where.at(a.final_state.id[i]);
            dx = std::max(dx, std::abs(b.final_state.x[j][0] - U * b.time - a.final_state.x[i][0]));
            dv = std::max(dv, std::abs(b.final_state.v[j][0] - U - a.final_state.v[i][0]));
            drho = std::max(drho, std::abs(b.final_state.rho[j] - a.final_state.rho[i]));
            de = std::max(de, std::abs(b.final_state.e[j] - a.final_state.e[i]));
        }
        MESSAGE(join(sets) << "max deviations x " << dx << " v " << dv << " rho " << drho << " e " << de);
        CHECK(dx < 1e-9);
        CHECK(dv < 1e-9);
        CHECK(drho < 1e-9);
        CHECK(de < 1e-9);
        CHECK(std::abs(a.l1.rho - b.l1.rho) < 1e-9);
    }
}

TEST_CASE("bitwise identical results with 1 and 2 threads") {
    SUBCASE("1D tube, about 1000 particles") {
        for (const auto& sets : all_schemes) {
            auto s = sets;
            s.insert(s.end(), {"mass=0.0005", "t_end=0.03"});
            CAPTURE(join(s));
            rsph::ShockTubeResult one, two;
            {
                tbb::global_control g(tbb::global_control::max_allowed_parallelism, 1);
                one = run_case("shock_tube_test1.yaml", s);
            }
            {
                tbb::global_control g(tbb::global_control::max_allowed_parallelism, 2);
                two = run_case("shock_tube_test1.yaml", s);
            }
            REQUIRE(one.final_state.size() > 1000);  // several parallel chunks
            CHECK(one.steps == two.steps);
            CHECK(one.final_state.x == two.final_state.x);
            CHECK(one.final_state.v == two.final_state.v);
            CHECK(one.final_state.e == two.final_state.e);
            CHECK(one.final_state.rho == two.final_state.rho);
            CHECK(one.final_state.h == two.final_state.h);
        }
    }
    SUBCASE("3D jittered periodic lattice, 3 steps of each scheme") {
        for (auto kind : {rsph::SchemeKind::sph, rsph::SchemeKind::gsph, rsph::SchemeKind::rsph}) {
            CAPTURE(static_cast<int>(kind));
            const auto one = run_lattice({kind, 1, 3}), two = run_lattice({kind, 2, 3, true, 300});
            CHECK(one.x == two.x);
            CHECK(one.v == two.v);
            CHECK(one.e == two.e);
            CHECK(one.rho == two.rho);
        }
    }
}

TEST_CASE("results do not depend on neighbour-list reuse or the pair blocks") {
    // Lists kept over steps (with the skin) or queried afresh each step, pairs evaluated once in
    // blocks of 2048, 97, 64 or 1 particles (1: every pair from both sides): bitwise the same run.
    for (auto kind : {rsph::SchemeKind::sph, rsph::SchemeKind::gsph, rsph::SchemeKind::rsph}) {
        CAPTURE(static_cast<int>(kind));
        std::size_t rebuilds = 0;
        const auto kept = run_lattice({kind, 2, 20, true, 2048}, &rebuilds);
        const auto fresh = run_lattice({kind, 2, 20, false, 97});
        const auto single = run_lattice({kind, 1, 20, true, 1});
        const auto blocks = run_lattice({kind, 2, 20, true, 64});
        CHECK(rebuilds >= 2);   // the first step and the spatial sort at step 16
        CHECK(rebuilds <= 10);  // ... and otherwise kept (velocities of 0.15 c spend the 5 % skin in ~3 steps)
        CHECK(kept.x == fresh.x);
        CHECK(kept.v == fresh.v);
        CHECK(kept.e == fresh.e);
        CHECK(kept.h == fresh.h);
        CHECK(kept.x == single.x);
        CHECK(kept.v == single.v);
        CHECK(kept.e == single.e);
        CHECK(kept.x == blocks.x);
        CHECK(kept.v == blocks.v);
        CHECK(kept.e == blocks.e);
        CHECK(kept.h == blocks.h);
    }
}

TEST_CASE("Test 1: RSPH resolves the shock more sharply than GSPH order 1 and SPH, without a contact wiggle") {
    const auto& base = rsph::test::case_params("shock_tube_test1.yaml", {});
    const double t = base.real("t_end");
    const rsph::riemann::ExactSolution exact({1.0, 0.0, 1.0}, {0.25, 0.0, 0.1795}, 1.4);
    const double p_star = exact.star().p, u_star = exact.star().u;
    const double rho_post = exact.rho_star_right();
    // shock speed from the mass flux across it
    const double s_shock = rho_post * u_star / (rho_post - 0.25);
    const double dx_pre = base.real("mass") / 0.25;

    auto measure = [&](const std::vector<std::string>& sets, double& width, double& wiggle) {
        const auto r = run_case("shock_tube_test1.yaml", sets);
        REQUIRE(r.failure.empty());
        const Profile pr = profile(r.final_state);
        width = shock_width(pr, rho_post, 0.25, s_shock * t, dx_pre);
        wiggle = contact_wiggle(pr, p_star, u_star * t, 0.03);
    };
    struct Scheme {
        const char* name;
        const char* label;
        std::vector<std::string> sets;
        double width = 0.0, wiggle = 0.0;
    };
    std::vector<Scheme> schemes = {{"rsph", "RSPH", {"scheme=rsph"}},
                                   {"gsph", "GSPH (order 1, HLLC)", {"scheme=gsph", "gsph.order=1", "riemann=hllc"}},
                                   {"sph", "SPH (alpha=1, beta=2)", {"scheme=sph", "sph.alpha=1", "sph.beta=2"}}};
    for (auto& s : schemes) measure(s.sets, s.width, s.wiggle);
    const Scheme &rs = schemes[0], &gs = schemes[1], &sp = schemes[2];
    MESSAGE("shock 10-90% width (pre-shock spacings): rsph " << rs.width << ", gsph " << gs.width << ", sph " << sp.width);
    MESSAGE("contact pressure wiggle max|p - p*|/p*: rsph " << rs.wiggle << ", gsph " << gs.wiggle << ", sph " << sp.wiggle);
    CHECK(rs.width < gs.width);
    CHECK(rs.width < sp.width);
    CHECK(rs.wiggle < 0.5 * sp.wiggle);
    CHECK(rs.wiggle < 0.02);  // measured 0.018; GSPH order 1: 0.013
    // ... and the record the docs' table is rendered from (cases/results/test1_properties.json)
    // holds them to the digits it keeps: RSPH_WRITE_RECORDS=1 writes it.
    using rsph::test::decimals;
    const int width_digits = 1, wiggle_digits = 3;
    if (rsph::test::writing_records()) {
        nlohmann::ordered_json j;
        j["made_by"] = "RSPH_WRITE_RECORDS=1 rsph_validation_tests -tc='Test 1: RSPH resolves*'";
        j["quantities"] = {{"shock_width", "the shock's 10-90 % density rise, in pre-shock particle spacings"},
                           {"contact_wiggle", "max |p - p*|/p* within 0.03 of the contact"}};
        j["decimals"] = {{"shock_width", width_digits}, {"contact_wiggle", wiggle_digits}};
        for (const auto& s : schemes)
            j["schemes"][s.name] = {{"label", s.label},
                                    {"sets", s.sets},
                                    {"shock_width", std::stod(decimals(width_digits, s.width))},
                                    {"contact_wiggle", std::stod(decimals(wiggle_digits, s.wiggle))}};
        rsph::test::write_record("test1_properties.json", j);
    }
    const auto record = rsph::test::read_record("test1_properties.json");
    CHECK(record.at("decimals").at("shock_width").get<int>() == width_digits);
    CHECK(record.at("decimals").at("contact_wiggle").get<int>() == wiggle_digits);
    for (const auto& s : schemes) {
        const std::string scheme = s.name;
        CAPTURE(scheme);
        const auto& rec = record.at("schemes").at(scheme);
        CHECK(rec.at("sets").get<std::vector<std::string>>() == s.sets);
        CHECK(decimals(width_digits, s.width) == decimals(width_digits, rec.at("shock_width").get<double>()));
        CHECK(decimals(wiggle_digits, s.wiggle) == decimals(wiggle_digits, rec.at("contact_wiggle").get<double>()));
    }
}

TEST_CASE("the h-rho iteration converges for every particle and step, also where the truncated kernel jumps") {
    // h_factor 1.0 puts neighbours on the 3h cut-off often; the root then sits on a jump of rho(h).
    for (const char* hf : {"h_factor=0.9", "h_factor=1.0", "h_factor=1.1"}) {
        CAPTURE(hf);
        const auto r = run_case("shock_tube_test1.yaml", {hf});
        REQUIRE(r.failure.empty());
        CHECK(r.density.not_converged == 0);
        CHECK(r.density.max_iterations_used < 60);
    }
}
