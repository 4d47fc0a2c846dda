// rsph command line: `rsph run CASE.yaml`, `rsph converge CASE.yaml`, `rsph bench`, `rsph keys`.
#include <malloc.h>

#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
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
#include "core/activity.hpp"
#include "driver/restart.hpp"
#include "io/build_id.hpp"
#include "io/limits.hpp"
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

const char* const threads_help = "worker threads (default 0: all cores; more than the hardware runs at once are cut to that)";

// A count from the command line: a whole number, in scientific notation too (--n 4e7, --steps 1e2),
// within [lo, hi] (hi infinite: no upper bound). CLI11 reads integer options with strtoll, which
// refuses 4e7, and states a check's range as a 309-digit number: these options are read as text
// and converted here.
double count_option(const std::string& option, const std::string& text, double lo, double hi) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v != std::floor(v) || v < lo ||
        v > hi) {
        const std::string range = std::isinf(hi) ? ">= " + rsph::io::number_text(lo)
                                             : "from " + rsph::io::number_text(lo) + " to " + rsph::io::number_text(hi);
        throw ParamError(option + ": expected a whole number " + range + ", got '" + text + "'");
    }
    return v;
}

double positive_option(const std::string& option, const std::string& text) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || !(v > 0.0))
        throw ParamError(option + ": expected a number > 0, got '" + text + "'");
    return v;
}

// --threads: 0 is every core the process may use; more than that is cut to it, with a note
// (oversubscribing only slows the run, and 100000 threads' stacks would exhaust the memory).
int threads_for(double requested) {
    const int hardware = tbb::info::default_concurrency();
    if (requested == 0.0) return hardware;
    if (requested > hardware) {
        std::cerr << "rsph: note: --threads " << rsph::io::count_text(requested) << ": this machine runs " << hardware
                  << " threads at once; using " << hardware << "\n";
        return hardware;
    }
    return static_cast<int>(requested);
}

// One line for a failed allocation: what was being done and, where operator new saw it, the size.
int out_of_memory(const std::string& what) {
    const std::size_t asked = rsph::activity::failed_request();
    std::cerr << "rsph: error: out of memory " << rsph::activity::describe() << what
              << (asked ? ", asking for " + rsph::io::bytes_text(static_cast<double>(asked)) + " at once" : std::string())
              << "\n";
    return 1;
}

int report_failure(const fs::path& case_file, const std::string& failure, const fs::path& out) {
    std::cerr << "rsph: error: " << case_file.string() << ": " << failure << "\n";
    // The folder holds this run's snapshots only (open_run_output), the last one good.
    std::string last;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec)) {
        const std::string name = e.path().filename().string();
        const bool later = name.size() > last.size() || (name.size() == last.size() && name > last);  // 10000 after 9999
        if (name.starts_with("snapshot_") && name.ends_with(".h5") && later) last = name;
    }
    if (last.empty())
        std::cerr << "rsph: no snapshot was written to " << out.string() << "\n";
    else
        std::cerr << "rsph: the last good snapshot, " << last << ", is kept in " << out.string() << "\n";
    return 3;
}

int run_command(const fs::path& case_file, const std::vector<std::string>& sets, fs::path out, int threads, bool quiet,
                const fs::path& restart, std::uint64_t progress_every) {
    const auto params = rsph::io::load_params(case_file, sets, schema_for);
    if (!restart.empty()) {
        // (only checkpoint.prev.bin: a run killed while it replaced its checkpoint, driver/restart.hpp)
        if (!fs::is_regular_file(restart / "checkpoint.bin") && !fs::is_regular_file(restart / "checkpoint.prev.bin"))
            throw ParamError("--restart " + restart.string() + ": no checkpoint.bin there");
        out = restart;
    }
    if (out.empty()) out = default_out(case_file);
    // Before the output folder exists: the snapshots must fit on its disk (those a continued run
    // finds there are written already).
    const bool jet = params.string("case") == "free_jet";
    const auto estimate = jet ? rsph::free_jet_estimate(params, rsph::free_jet_from_params(params))
                              : rsph::shock_tube_estimate(params, rsph::shock_tube_from_params(params));
    double written = 0.0;
    std::error_code ec;
    if (!restart.empty())
        for (const auto& e : fs::directory_iterator(out, ec))
            written += e.path().filename().string().starts_with("snapshot_") && e.path().extension() == ".h5";
    rsph::io::check_disk(params, estimate, out, written);
    rsph::activity::set("setting up the case (" + rsph::io::count_text(estimate.particles) + " particles, about " +
                        rsph::io::bytes_text(rsph::io::memory_bytes(estimate.dimension, estimate.h_factor, estimate.particles)) +
                        " estimated)");
    rsph::RunOptions opt;
    opt.out = out;
    opt.threads = threads;
    opt.progress = quiet ? rsph::Progress::Mode::off : rsph::Progress::Mode::auto_detect;
    opt.progress_every = progress_every;
    if (!restart.empty()) opt.restart = restart;
    if (jet) {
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
            const auto estimate = rsph::shock_tube_estimate(all[s][k], rsph::shock_tube_from_params(all[s][k]));
            rsph::activity::set("setting up " + variants[s].name + " level " + std::to_string(k) + " (" +
                                rsph::io::count_text(estimate.particles) + " particles)");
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
    // Past a file-size limit (ulimit -f) a write then fails with EFBIG and the run stops with its
    // one-line write error, instead of the process being killed by SIGXFSZ mid-file.
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"rsph: SPH, Godunov SPH and random-choice SPH (Cao, Patra & Pitman) for compressible gas dynamics"};
    app.require_subcommand(1);
    app.footer(keys_help());
    app.set_version_flag("--version", [] {
        return std::string("rsph ") + RSPH_VERSION + " (build " + rsph::io::build_id() + ")";
    });

    fs::path case_file, out, restart;
    std::vector<std::string> sets;
    // Counts are read as text and converted by count_option (see there).
    std::string threads_text = "0", progress_text = "100", levels_text = "5", mass_text, dim_text = "3",
                n_text = "100000", steps_text = "10", pair_block_text;
    bool quiet = false;

    auto* run = app.add_subcommand("run", "run a case file");
    run->add_option("case", case_file, "case file (YAML)")->required();
    run->add_option("--set", sets, "override a key: --set key=value (dotted path), repeatable");
    run->add_option("--out", out, "output folder (default out/<case name>)");
    run->add_option("--threads", threads_text, threads_help);
    run->add_flag("--quiet", quiet, "no progress line");
    run->add_option("--progress-every", progress_text, "steps between progress lines when stderr is not a terminal (>= 1)");
    run->add_option("--restart", restart, "continue the run in DIR from its checkpoint.bin (written every checkpoint.interval), writing into DIR");
    run->footer(keys_help());

    std::vector<std::string> schemes{"rsph", "gsph", "gsph2", "sph"};
    auto* conv = app.add_subcommand("converge", "convergence study: halve the particle mass level by level");
    conv->add_option("case", case_file, "case file (YAML)")->required();
    conv->add_option("--set", sets, "override a key: --set key=value, repeatable");
    conv->add_option("--schemes", schemes, "variants among rsph, sph, gsph, gsph2, gsph-roe")->delimiter(',');
    conv->add_option("--levels", levels_text, "number of levels (2 to 12)");
    conv->add_option("--mass", mass_text, "particle mass of the first level (> 0; default: the case's mass)");
    conv->add_option("--out", out, "output folder (default out/<case>_convergence)");
    conv->add_option("--threads", threads_text, threads_help);
    conv->footer(keys_help());

    rsph::app::BenchOptions bopt;
    auto* bench = app.add_subcommand("bench", "time the whole step on a generated periodic box; prints one JSON line");
    bench->add_option("--dim", dim_text, "dimension (1 to 3)");
    bench->add_option("--n", n_text, "particles, rounded to a whole lattice (1 to 4294967295, 4e7 alike; the memory they need is checked)");
    bench->add_option("--scheme", bopt.scheme, "sph, gsph, gsph2 or rsph");
    bench->add_option("--steps", steps_text, "timed steps after one warm-up step (1 to 1e9)");
    bench->add_option("--threads", threads_text, threads_help);
    bench->add_flag("--jump", bopt.density_jump, "Sod-like density jump at mid-x instead of uniform density");
    bench->add_option("--pair-block", pair_block_text,
                      "particles per block of the pair forces' pair-once evaluation (>= 1, default 2048; results do not depend on it)");
    bench->add_option("--graph", bopt.graph, "task graph: stages (a barrier per stage) or blocks (dataflow over particle blocks)")
        ->check(CLI::IsMember({"stages", "blocks"}));

    bool markdown = false;
    auto* keys = app.add_subcommand("keys", "list every case-file key of every case with its default and allowed values");
    bool shared_only = false;
    keys->add_flag("--markdown", markdown, "as one Markdown table (docs/keys.md)");
    keys->add_flag("--shared", shared_only, "with --markdown: only the keys every case has alike (the README's key table)");

    // Command-line errors exit 2 with one line, as case-file errors do (CLI11_PARSE would exit
    // with CLI11's own codes, 104-114); --help and --version exit 0.
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
        std::string what = e.what();
        for (char& c : what) c = c == '\n' ? ' ' : c;
        std::cerr << "rsph: error: " << what << " (rsph --help lists the commands and options)\n";
        return 2;
    }
    if (*keys) {
        if (markdown)
            std::fputs(rsph::io::describe_schemas_markdown({&rsph::shock_tube_schema(), &rsph::free_jet_schema()}, shared_only)
                           .c_str(),
                       stdout);
        else
            std::fputs(keys_help().c_str() + 1, stdout);
        return 0;
    }

    try {
        const int nthreads = threads_for(count_option("--threads", threads_text, 0, HUGE_VAL));
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(nthreads));
        if (*run) {
            const auto progress_every = static_cast<std::uint64_t>(count_option("--progress-every", progress_text, 1, 1e18));
            return run_command(case_file, sets, out, nthreads, quiet, restart, progress_every);
        }
        if (*bench) {
            bopt.dim = static_cast<int>(count_option("--dim", dim_text, 1, 3));
            bopt.n = static_cast<long>(count_option("--n", n_text, 1, rsph::io::max_indexable_particles));
            bopt.steps = static_cast<int>(count_option("--steps", steps_text, 1, 1e9));
            if (!pair_block_text.empty())
                bopt.pair_block = static_cast<long>(count_option("--pair-block", pair_block_text, 1, 1e9));
            bopt.threads = nthreads;
            return rsph::app::bench_command(bopt);
        }
        const int levels = static_cast<int>(count_option("--levels", levels_text, 2, 12));
        const double mass0 = mass_text.empty() ? 0.0 : positive_option("--mass", mass_text);
        return converge_command(case_file, sets, out, schemes, levels, mass0, nthreads);
    } catch (const rsph::RunAlreadyComplete& done) {
        std::printf("rsph: %s\n", done.what());
        return 0;
    } catch (const ParamError& e) {
        std::cerr << "rsph: error: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        return out_of_memory("");
    } catch (const std::length_error&) {
        return out_of_memory(": a size beyond what can be allocated");
    } catch (const std::exception& e) {
        std::cerr << "rsph: error: " << e.what() << "\n";
        return 1;
    }
}
