#include "cases/initial_conditions_case.hpp"

#include <cmath>

#include "cases/conserved.hpp"
#include "cases/scheme_keys.hpp"
#include "driver/case_driver.hpp"
#include "io/initial_conditions.hpp"

namespace rsph {

using io::KeyType;

const io::Schema& initial_conditions_schema() {
    static const io::Schema schema = [] {
        io::Schema s;
        s.name = "initial_conditions";
        auto& k = s.keys;
        k.push_back(io::key("case", KeyType::string, std::nullopt, "case type").one_of({"initial_conditions"}));
        k.push_back(io::key("description", KeyType::string, "", "free text, copied to summary.json"));
        k.push_back(io::key("file", KeyType::string, std::nullopt,
                            "HDF5 file in the SWIFT/GADGET IC layout, or an rsph snapshot (a relative path is read from "
                            "the case file's folder)"));
        k.push_back(io::key("boundary", KeyType::string, "periodic",
                            "periodic: the box wraps on every axis; open: no boundary, the gas expands freely")
                        .one_of({"periodic", "open"}));
        for (const char* axis : {"x", "y", "z"})
            k.push_back(io::key(std::string("box.") + axis, KeyType::real, "0",
                                std::string("box length along ") + axis + " (0: the file's BoxSize; the box starts at 0)")
                            .at_least(0.0));
        k.push_back(io::key("t_end", KeyType::real, std::nullopt, "final time").greater_than(0.0));
        add_scheme_keys(s);
        return s;
    }();
    return schema;
}

std::filesystem::path initial_conditions_file(const io::Params& p) {
    const std::filesystem::path file = p.string("file");
    if (file.empty()) p.fail("file", "must name a file");
    return file.is_absolute() ? file : std::filesystem::path(p.source).parent_path() / file;
}

namespace {

// The box of the run: the YAML's lengths where given, else the file's BoxSize, from the file's
// lower corner (0 unless it is an rsph snapshot).
template <int D>
Box<D> ic_box(const io::Params& p, const io::InitialConditions& ic) {
    Box<D> box;
    const char* keys[3] = {"box.x", "box.y", "box.z"};
    for (int k = 0; k < D; ++k) {
        const double given = p.real(keys[k]);
        box.lo[k] = ic.box_lower_corner[k];
        box.hi[k] = box.lo[k] + (given > 0.0 ? given : ic.box_size[k]);
        box.periodic[k] = p.string("boundary") == "periodic";
    }
    return box;
}

// Particles as the file gives them, in its order; every one fluid. Without SmoothingLength, h
// starts at h_factor times the mean spacing of the box (the density stage then iterates it).
// In a periodic box a particle on the upper face is wrapped to the lower one; one outside the
// box is refused, naming the row.
template <int D>
Particles<D> ic_particles(const io::Params& p, const io::InitialConditions& ic, const Box<D>& box,
                          const std::filesystem::path& file) {
    const IdealGas eos{p.real("gamma")};
    const std::size_t n = ic.size();
    double volume = 1.0;
    for (int k = 0; k < D; ++k) volume *= box.hi[k] - box.lo[k];
    const double h_mean = h_factor_of(p) * std::pow(volume / static_cast<double>(n), 1.0 / D);
    Particles<D> parts;
    parts.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> x, v;
        for (int k = 0; k < D; ++k) {
            x[k] = ic.coordinates[3 * i + k];
            v[k] = ic.velocities[3 * i + k];
            if (box.periodic[k] && !(x[k] >= box.lo[k] && x[k] <= box.hi[k]))
                throw io::ParamError(file.string() + ": initial conditions: dataset /PartType0/Coordinates: row " +
                                     std::to_string(i) + " lies outside the periodic box [" +
                                     io::number_text(box.lo[k]) + ", " + io::number_text(box.hi[k]) + ") on axis " +
                                     std::to_string(k) + " (" + io::number_text(x[k]) + ")");
        }
        const double h = ic.smoothing_lengths.empty() ? h_mean : ic.smoothing_lengths[i];
        const double rho = ic.masses[i] * std::pow(h_factor_of(p) / h, D);  // a start; the density stage sums it
        parts.x[i] = box.wrap(x);
        parts.v[i] = v;
        parts.vhalf[i] = v;
        parts.m[i] = ic.masses[i];
        parts.e[i] = ic.internal_energies[i];
        parts.h[i] = h;
        parts.rho[i] = rho;
        parts.p[i] = eos.pressure(rho, parts.e[i]);
        parts.c[i] = eos.sound_speed(rho, parts.p[i]);
        parts.id[i] = ic.ids.empty() ? i : ic.ids[i];
        parts.kind[i] = ParticleKind::fluid;
    }
    return parts;
}

template <int D, class Kernel>
struct InitialConditionsCase {
    using Context = StepContext<D, Kernel>;
    static constexpr const char* name = "initial_conditions";
    InitialConditionsCase(const io::Params& p, const io::InitialConditions& i, std::filesystem::path f)
        : params(p), ic(i), file(std::move(f)) {}
    const io::Params& params;
    const io::InitialConditions& ic;
    std::filesystem::path file;
    ConservedTotals start, end;
    std::size_t particles = 0;
    std::uint64_t steps = 0;

    const io::Schema& schema() const { return initial_conditions_schema(); }
    io::UnitSystem units() const { return {}; }
    void set_up(Context& ctx) {
        ctx.box = ic_box<D>(params, ic);
        ctx.parts = ic_particles<D>(params, ic, ctx.box, file);
        start = conserved_totals(ctx.parts);
    }
    void initialise(Context&) {}
    void save(nlohmann::json& meta) const { meta["start"] = start.to_json(); }
    void restore(const io::CheckpointHeader& h) { start = h.read("start", ConservedTotals::from_json); }
    void finish(Context& ctx, const RunEnd&) {
        end = conserved_totals(ctx.parts);
        particles = ctx.parts.size();
    }
    void write_final(const std::filesystem::path&) const {}
    void summarise(nlohmann::json& j, const RunEnd&) const {
        j["initial_conditions"] = {{"file", file.string()}, {"dimension", D}};
        j["particles"] = {{"fluid", particles}};
        j["conserved"] = {{"start", start.to_json()}, {"end", end.to_json()}};
    }
};

template <int D>
CaseOutcome run_dimension(const io::Params& p, const io::InitialConditions& ic, const std::filesystem::path& file,
                          const RunOptions& opt) {
    return with_kernel<D>(kernel_of(p), [&]<class Kernel>() {
        InitialConditionsCase<D, Kernel> c(p, ic, file);
        StepContext<D, Kernel> ctx;
        const RunEnd end = drive_case(c, ctx, p, opt);
        return case_outcome(end, p, D, c.particles);
    });
}

}  // namespace

io::RunEstimate initial_conditions_estimate(const io::Params& p) {
    const auto file = initial_conditions_file(p);
    const io::InitialConditionsHeader h = io::read_initial_conditions_header(file);
    io::RunEstimate e;
    e.count_key = "file";
    e.dimension = h.dimension;
    e.h_factor = h_factor_of(p);
    e.support_factor = support_factor_of(p);
    e.fluid = static_cast<double>(h.particles);
    e.particles = e.fluid;
    e.snapshot_particles = e.fluid;
    e.count_detail = file.string() + " holds " + io::count_text(e.fluid) + " particles";
    // The first step is not known before the density sum; the step limit is checked by the run.
    e.t_end = p.real("t_end");
    e.dt = e.t_end;
    e.snapshots = io::snapshot_count(e.t_end, p.real("output.interval"));
    e.checkpoints = io::checkpoint_count(e.t_end, p.real("checkpoint.interval"));
    e.steps = io::step_count(e.t_end, e.dt, e.snapshots, e.checkpoints);
    io::check_run_estimate(p, e);
    return e;
}

CaseOutcome run_initial_conditions(const io::Params& p, const RunOptions& opt) {
    const auto file = initial_conditions_file(p);
    const io::InitialConditions ic = io::read_initial_conditions(file);
    switch (ic.dimension) {
        case 1: return run_dimension<1>(p, ic, file, opt);
        case 2: return run_dimension<2>(p, ic, file, opt);
        default: return run_dimension<3>(p, ic, file, opt);
    }
}

}  // namespace rsph
