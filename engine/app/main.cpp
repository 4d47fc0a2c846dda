// rsph command line: `rsph run CASE.yaml`, `rsph converge CASE.yaml`, `rsph bench`, `rsph keys`.
#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "app/bench_command.hpp"
#include "cases/free_jet_case.hpp"
#include "cases/free_jet_run.hpp"
#include "cases/shock_tube_case.hpp"
#include "cases/shock_tube_run.hpp"
#include "io/build_id.hpp"
#include "io/params.hpp"
#include "io/run_output.hpp"

namespace {

namespace fs = std::filesystem;
using rsph::io::ParamError;

const rsph::io::Schema& schema_for(const std::string& name, const std::string& source) {
    if (name == "shock_tube") return rsph::shock_tube_schema();
    if (name == "free_jet") return rsph::free_jet_schema();
    throw ParamError(source + ": key 'case': unknown case '" + name + "' (known: shock_tube, free_jet)");
}

std::string keys_help() {
    return "\n" + rsph::io::describe_schema(rsph::shock_tube_schema()) + "\n" +
           rsph::io::describe_schema(rsph::free_jet_schema());
}

fs::path default_out(const fs::path& case_file) { return fs::path("out") / case_file.stem(); }

int report_failure(const fs::path& case_file, const std::string& failure, const fs::path& out) {
    std::cerr << "rsph: error: " << case_file.string() << ": " << failure
              << "\nrsph: the last good snapshot is kept in " << out.string() << "\n";
    return 3;
}

int run_command(const fs::path& case_file, const std::vector<std::string>& sets, fs::path out, int threads, bool quiet,
                const fs::path& restart, std::uint64_t progress_every) {
    const auto params = rsph::io::load_params(case_file, sets, schema_for);
    if (!restart.empty()) {
        if (!fs::is_regular_file(restart / "checkpoint.bin"))
            throw ParamError("--restart " + restart.string() + ": no checkpoint.bin there");
        out = restart;
    }
    if (out.empty()) out = default_out(case_file);
    rsph::RunOptions opt;
    opt.out = out;
    opt.threads = threads;
    opt.progress = quiet ? rsph::Progress::Mode::off : rsph::Progress::Mode::auto_detect;
    opt.progress_every = progress_every;
    if (!restart.empty()) opt.restart = restart;
    if (params.string("case") == "free_jet") {
        const auto r = rsph::run_free_jet(params, opt);
        if (!r.failure.empty()) return report_failure(case_file, r.failure, out);
        std::printf("%s: %s, %llu steps to t = %g s in %.1f s (%.3g particle-updates/s), %zu particles at the end\n",
                    case_file.string().c_str(), params.string("scheme").c_str(),
                    static_cast<unsigned long long>(r.steps), r.time, r.wall_seconds, r.updates_per_second,
                    r.final_state.size());
        std::printf("%10s %14s %22s\n", "t [s]", "jet front [m]", "momentum estimate [m]");
        for (const auto& f : r.front) std::printf("%10.4g %14.4g %22.4g\n", f.time, f.front, f.estimate);
        return 0;
    }
    const auto r = rsph::run_shock_tube(params, opt);
    if (!r.failure.empty()) return report_failure(case_file, r.failure, out);
    std::printf("%s: %s, %llu steps to t = %g in %.2f s; L1 rho %.6f v %.6f p %.6f e %.6f -> %s\n",
                case_file.string().c_str(), params.string("scheme").c_str(),
                static_cast<unsigned long long>(r.steps), r.time, r.wall_seconds, r.l1.rho, r.l1.v, r.l1.p, r.l1.e,
                out.string().c_str());
    return 0;
}

struct Variant {
    std::string name;
    std::vector<std::string> sets;
};

std::optional<Variant> variant(const std::string& name) {
    if (name == "rsph") return Variant{name, {"scheme=rsph"}};
    if (name == "sph") return Variant{name, {"scheme=sph"}};
    if (name == "gsph") return Variant{name, {"scheme=gsph", "gsph.order=1", "riemann=hllc"}};
    if (name == "gsph-roe") return Variant{name, {"scheme=gsph", "gsph.order=1", "riemann=roe"}};
    if (name == "gsph2") return Variant{name, {"scheme=gsph", "gsph.order=2", "riemann=hllc"}};
    return std::nullopt;
}

int converge_command(const fs::path& case_file, const std::vector<std::string>& sets, fs::path out,
                     const std::vector<std::string>& schemes, int levels, double mass0, int threads) {
    // Validate everything before any run: the file, every variant, every level.
    std::vector<Variant> variants;
    for (const auto& s : schemes) {
        auto v = variant(s);
        if (!v) throw ParamError("--schemes: unknown scheme variant '" + s + "' (rsph, sph, gsph, gsph2, gsph-roe)");
        variants.push_back(*v);
    }
    const auto base = rsph::io::load_params(case_file, sets, schema_for);
    // A level halves the particle mass and is scored against the exact Riemann solution: only the
    // shock tube has both.
    if (base.string("case") != "shock_tube")
        throw ParamError(case_file.string() + ": key 'case': rsph converge supports case shock_tube only (this file is '" +
                         base.string("case") + "')");
    if (mass0 <= 0.0) mass0 = base.real("mass");
    if (out.empty()) out = fs::path("out") / (case_file.stem().string() + "_convergence");

    std::ostringstream csv, md;
    csv.precision(10);
    csv << "scheme,level,mass,particles,l1_rho,l1_v,l1_p,l1_e,order_rho,steps,wall_seconds\n";
    md << "| scheme | m | N | L1(rho) | order | L1(v) | L1(p) | L1(e) |\n|---|---|---|---|---|---|---|---|\n";
    std::vector<std::vector<rsph::io::Params>> all(variants.size());
    for (std::size_t s = 0; s < variants.size(); ++s)
        for (int k = 0; k < levels; ++k) {
            auto over = sets;
            over.insert(over.end(), variants[s].sets.begin(), variants[s].sets.end());
            char m[64];
            std::snprintf(m, sizeof m, "mass=%.17g", mass0 / std::pow(2.0, k));
            over.push_back(m);
            all[s].push_back(rsph::io::load_params(case_file, over, schema_for));
            rsph::shock_tube_from_params(all[s].back());
        }
    fs::create_directories(out);
    std::printf("%-9s %-10s %6s %12s %8s\n", "scheme", "mass", "N", "L1(rho)", "order");
    for (std::size_t s = 0; s < variants.size(); ++s) {
        double prev = 0.0;
        for (int k = 0; k < levels; ++k) {
            rsph::ShockTubeOptions opt;
            opt.threads = threads;
            const auto r = rsph::run_shock_tube(all[s][k], opt);
            if (!r.failure.empty()) {
                std::cerr << "rsph: error: " << variants[s].name << " level " << k << ": " << r.failure << "\n";
                return 3;
            }
            const double order = k > 0 ? std::log2(prev / r.l1.rho) : std::nan("");
            prev = r.l1.rho;
            const double mass = all[s][k].real("mass");
            char order3[32] = "-", order2[32] = "-";  // rounded, not truncated
            if (k > 0) {
                std::snprintf(order3, sizeof order3, "%.3f", order);
                std::snprintf(order2, sizeof order2, "%.2f", order);
            }
            std::printf("%-9s %-10.6g %6zu %12.6f %8s\n", variants[s].name.c_str(), mass, r.l1.n, r.l1.rho, order3);
            csv << variants[s].name << ',' << k << ',' << mass << ',' << r.l1.n << ',' << r.l1.rho << ',' << r.l1.v << ','
                << r.l1.p << ',' << r.l1.e << ',' << (k > 0 ? std::to_string(order) : "") << ',' << r.steps << ','
                << r.wall_seconds << '\n';
            char row[256];
            std::snprintf(row, sizeof row, "| %s | %.6g | %zu | %.6f | %s | %.6f | %.6f | %.6f |\n", variants[s].name.c_str(),
                          mass, r.l1.n, r.l1.rho, order2, r.l1.v,
                          r.l1.p, r.l1.e);
            md << row;
        }
    }
    rsph::io::write_text_atomic(out / "convergence.csv", csv.str());
    rsph::io::write_text_atomic(out / "convergence.md", md.str());
    std::printf("wrote %s and %s\n", (out / "convergence.csv").string().c_str(), (out / "convergence.md").string().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // Arrays of 1 MiB and more straight from mmap, returned to the system when freed. glibc's
    // default threshold rises after each such free, up to 32 MiB, after which per-particle arrays
    // come from the heap and a re-sort or rebuild can leave freed ones resident beside the new
    // ones, so the peak memory would depend on the history of the heap (GSPH order 2 at 10^6:
    // 1047-1055 B per particle with glibc's default, 919-921 with this; docs/performance.md).
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    CLI::App app{"rsph: SPH, Godunov SPH and random-choice SPH (Cao, Patra & Pitman) for compressible gas dynamics"};
    app.require_subcommand(1);
    app.footer(keys_help());
    app.set_version_flag("--version", [] {
        return std::string("rsph ") + RSPH_VERSION + " (build " + rsph::io::build_id() + ")";
    });

    fs::path case_file, out, restart;
    std::vector<std::string> sets;
    int threads = 0;
    bool quiet = false;
    std::uint64_t progress_every = 100;

    auto* run = app.add_subcommand("run", "run a case file");
    run->add_option("case", case_file, "case file (YAML)")->required();
    run->add_option("--set", sets, "override a key: --set key=value (dotted path), repeatable");
    run->add_option("--out", out, "output folder (default out/<case name>)");
    run->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    run->add_flag("--quiet", quiet, "no progress line");
    run->add_option("--progress-every", progress_every, "steps between progress lines when stderr is not a terminal")
        ->check(CLI::PositiveNumber);
    run->add_option("--restart", restart, "continue the run in DIR from its checkpoint.bin (written every checkpoint.interval), writing into DIR");
    run->footer(keys_help());

    std::vector<std::string> schemes{"rsph", "gsph", "gsph2", "sph"};
    int levels = 5;
    double mass0 = 0.0;
    auto* conv = app.add_subcommand("converge", "convergence study: halve the particle mass level by level");
    conv->add_option("case", case_file, "case file (YAML)")->required();
    conv->add_option("--set", sets, "override a key: --set key=value, repeatable");
    conv->add_option("--schemes", schemes, "variants among rsph, sph, gsph, gsph2, gsph-roe")->delimiter(',');
    conv->add_option("--levels", levels, "number of levels")->check(CLI::Range(2, 12));
    conv->add_option("--mass", mass0, "particle mass of the first level (default: the case's mass)");
    conv->add_option("--out", out, "output folder (default out/<case>_convergence)");
    conv->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    conv->footer(keys_help());

    rsph::app::BenchOptions bopt;
    auto* bench = app.add_subcommand("bench", "time the whole step on a generated periodic box; prints one JSON line");
    bench->add_option("--dim", bopt.dim, "dimension")->check(CLI::Range(1, 3));
    bench->add_option("--n", bopt.n, "particles (rounded to a whole lattice)")->check(CLI::PositiveNumber);
    bench->add_option("--scheme", bopt.scheme, "sph, gsph, gsph2 or rsph");
    bench->add_option("--steps", bopt.steps, "timed steps (after one warm-up step)")->check(CLI::PositiveNumber);
    bench->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    bench->add_flag("--jump", bopt.density_jump, "Sod-like density jump at mid-x instead of uniform density");
    bench->add_option("--pair-block", bopt.pair_block,
                      "particles per block of the pair forces' pair-once evaluation (default 2048; results do not depend on it)")
        ->check(CLI::PositiveNumber);
    bench->add_option("--graph", bopt.graph, "task graph: stages (a barrier per stage) or blocks (dataflow over particle blocks)")
        ->check(CLI::IsMember({"stages", "blocks"}));

    bool markdown = false;
    auto* keys = app.add_subcommand("keys", "list every case-file key of every case with its default and allowed values");
    bool shared_only = false;
    keys->add_flag("--markdown", markdown, "as one Markdown table (docs/keys.md)");
    keys->add_flag("--shared", shared_only, "with --markdown: only the keys every case has alike (the README's key table)");

    CLI11_PARSE(app, argc, argv);
    if (*keys) {
        if (markdown)
            std::fputs(rsph::io::describe_schemas_markdown({&rsph::shock_tube_schema(), &rsph::free_jet_schema()}, shared_only)
                           .c_str(),
                       stdout);
        else
            std::fputs(keys_help().c_str() + 1, stdout);
        return 0;
    }

    const int nthreads = threads > 0 ? threads : tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(nthreads));
    try {
        if (*run) return run_command(case_file, sets, out, nthreads, quiet, restart, progress_every);
        if (*bench) {
            bopt.threads = nthreads;
            return rsph::app::bench_command(bopt);
        }
        return converge_command(case_file, sets, out, schemes, levels, mass0, nthreads);
    } catch (const ParamError& e) {
        std::cerr << "rsph: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rsph: error: " << e.what() << "\n";
        return 1;
    }
}
