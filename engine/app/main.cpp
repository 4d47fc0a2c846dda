// rsph command line: `rsph run CASE.yaml`, `rsph converge CASE.yaml`, `rsph bench`, `rsph keys`.
#include <malloc.h>

#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <unistd.h>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "app/bench_command.hpp"
#include "cases/registry.hpp"
#include "core/activity.hpp"
#include "distributed/comm.hpp"
#include "driver/case_driver.hpp"
#include "driver/restart.hpp"
#include "io/build_id.hpp"
#include "io/limits.hpp"
#include "io/params.hpp"
#include "io/run_output.hpp"

namespace {

namespace fs = std::filesystem;
using rsph::io::ParamError;

std::string keys_help() {
    std::string text;
    for (const auto& c : rsph::case_registry()) text += "\n" + rsph::io::describe_schema(c.schema());
    return text;
}

std::vector<const rsph::io::Schema*> all_schemas() {
    std::vector<const rsph::io::Schema*> s;
    for (const auto& c : rsph::case_registry()) s.push_back(&c.schema());
    return s;
}

fs::path default_out(const fs::path& case_file) { return fs::path("out") / case_file.stem(); }

const char* const threads_help = "worker threads (default 0: all cores, under mpirun each rank its share of the node; more than the hardware runs at once are cut to that)";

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
    if (requested == 0.0) {
        // The default under mpirun: ranks that share this node unbound (mpirun --bind-to none)
        // share its cores; a rank bound to k cores sees k.
        const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
        const long online = sysconf(_SC_NPROCESSORS_ONLN);
        if (local && rsph::Comm::world().distributed() && online > 0 && hardware >= online)
            return std::max(1, hardware / std::max(1, std::atoi(local)));
        return hardware;
    }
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
    const auto params = rsph::io::load_params(case_file, sets, rsph::schema_of_case);
    const rsph::CaseEntry& entry = rsph::find_case(params.string("case"), params.source);
    if (!restart.empty()) {
        // (only checkpoint.prev.bin: a run killed while it replaced its checkpoint, driver/restart.hpp)
        if (!fs::is_regular_file(restart / "checkpoint.bin") && !fs::is_regular_file(restart / "checkpoint.prev.bin"))
            throw ParamError("--restart " + restart.string() + ": no checkpoint.bin there");
        out = restart;
    }
    if (out.empty()) out = default_out(case_file);
    // Before the output folder exists: the snapshots must fit on its disk (those a continued run
    // finds there are written already).
    const auto estimate = entry.estimate(params);
    double written = 0.0;
    std::error_code ec;
    if (!restart.empty())
        for (const auto& e : fs::directory_iterator(out, ec))
            written += e.path().filename().string().starts_with("snapshot_") && e.path().extension() == ".h5";
    rsph::io::check_disk(params, estimate, out, written);
    rsph::activity::set("setting up the case (" + rsph::io::count_text(estimate.particles) + " particles, about " +
                        rsph::io::bytes_text(rsph::io::memory_bytes(estimate.dimension, estimate.memory_h_factor(), estimate.particles)) +
                        " estimated)");
    rsph::RunOptions opt;
    opt.out = out;
    opt.threads = threads;
    opt.progress = quiet ? rsph::Progress::Mode::off : rsph::Progress::Mode::auto_detect;
    opt.progress_every = progress_every;
    if (!restart.empty()) opt.restart = restart;
    const rsph::CaseOutcome r = entry.run(params, opt);
    if (!r.failure.empty()) return report_failure(case_file, r.failure, out);
    for (const auto& line : r.lines) std::printf("%s\n", line.c_str());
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
                     const std::vector<std::string>& schemes, int levels, const std::string& mass0, int threads) {
    // Validate everything before any run: the file, every variant, every level.
    std::vector<Variant> variants;
    for (const auto& s : schemes) {
        auto v = variant(s);
        if (!v) throw ParamError("--schemes: unknown scheme variant '" + s + "' (rsph, sph, gsph, gsph2, gsph-roe)");
        variants.push_back(*v);
    }
    auto first = sets;
    if (!mass0.empty()) first.push_back("mass=" + mass0);
    const auto base = rsph::io::load_params(case_file, first, rsph::schema_of_case);
    const rsph::CaseEntry& entry = rsph::find_case(base.string("case"), base.source);
    // A level refines the case's resolution and is scored against its reference solution: only
    // cases that have one can converge.
    if (!entry.refine) {
        std::string with;
        for (const auto& c : rsph::case_registry())
            if (c.refine) with += (with.empty() ? "" : ", ") + c.name;
        throw ParamError(case_file.string() + ": key 'case': rsph converge needs a case with a reference solution (" +
                         with + "); this file is '" + entry.name + "'");
    }
    if (out.empty()) out = fs::path("out") / (case_file.stem().string() + "_convergence");

    // Every level's override (e.g. "mass=0.0015"): its key names the resolution column.
    std::vector<std::string> level_sets;
    for (int k = 0; k < levels; ++k) level_sets.push_back(entry.refine(base, k));
    const std::string res_key = level_sets.front().substr(0, level_sets.front().find('='));
    std::ostringstream csv, md;
    csv.precision(10);
    csv << "scheme,level," << res_key << ",particles,l1_rho,l1_v,l1_p,l1_e,order_rho,steps,wall_seconds\n";
    md << "| scheme | " << (res_key == "mass" ? "m" : res_key)
       << " | N | L1(rho) | order | L1(v) | L1(p) | L1(e) |\n|---|---|---|---|---|---|---|---|\n";
    std::vector<std::vector<rsph::io::Params>> all(variants.size());
    for (std::size_t s = 0; s < variants.size(); ++s)
        for (int k = 0; k < levels; ++k) {
            auto over = first;
            over.insert(over.end(), variants[s].sets.begin(), variants[s].sets.end());
            over.push_back(level_sets[k]);
            all[s].push_back(rsph::io::load_params(case_file, over, rsph::schema_of_case));
            entry.estimate(all[s].back());
        }
    fs::create_directories(out);
    std::printf("%-9s %-10s %6s %12s %8s\n", "scheme", res_key.c_str(), "N", "L1(rho)", "order");
    for (std::size_t s = 0; s < variants.size(); ++s) {
        double prev = 0.0;
        for (int k = 0; k < levels; ++k) {
            rsph::RunOptions opt;
            opt.threads = threads;
            const auto estimate = entry.estimate(all[s][k]);
            rsph::activity::set("setting up " + variants[s].name + " level " + std::to_string(k) + " (" +
                                rsph::io::count_text(estimate.particles) + " particles)");
            const auto r = entry.run(all[s][k], opt);
            if (!r.failure.empty()) {
                std::cerr << "rsph: error: " << variants[s].name << " level " << k << ": " << r.failure << "\n";
                return 3;
            }
            const rsph::ReferenceErrors& l1 = *r.errors;
            const double order = k > 0 ? std::log2(prev / l1.rho) : std::nan("");
            prev = l1.rho;
            const double res = all[s][k].real(res_key);
            char order3[32] = "-", order2[32] = "-";  // rounded, not truncated
            if (k > 0) {
                std::snprintf(order3, sizeof order3, "%.3f", order);
                std::snprintf(order2, sizeof order2, "%.2f", order);
            }
            std::printf("%-9s %-10.6g %6zu %12.6f %8s\n", variants[s].name.c_str(), res, l1.particles, l1.rho, order3);
            csv << variants[s].name << ',' << k << ',' << res << ',' << l1.particles << ',' << l1.rho << ',' << l1.v << ','
                << l1.p << ',' << l1.e << ',' << (k > 0 ? std::to_string(order) : "") << ',' << r.steps << ','
                << r.wall_seconds << '\n';
            char row[256];
            std::snprintf(row, sizeof row, "| %s | %.6g | %zu | %.6f | %s | %.6f | %.6f | %.6f |\n", variants[s].name.c_str(),
                          res, l1.particles, l1.rho, order2, l1.v, l1.p, l1.e);
            md << row;
        }
    }
    rsph::io::write_text_atomic(out / "convergence.csv", csv.str());
    rsph::io::write_text_atomic(out / "convergence.md", md.str());
    std::printf("wrote %s and %s\n", (out / "convergence.csv").string().c_str(), (out / "convergence.md").string().c_str());
    return 0;
}

}  // namespace

// A non-root rank's own stderr (its ordinary output is closed, see main).
int rank_stderr = -1;

// An error on this rank alone: the other ranks may wait for it in an exchange, so stop them all.
int one_rank_failed(int rc) {
    const rsph::Comm& comm = rsph::Comm::world();
    if (!comm.distributed()) return rc;
    if (rank_stderr >= 0) {
        const std::string note = "rsph: rank " + std::to_string(comm.rank()) + " failed (exit " + std::to_string(rc) + ")\n";
        [[maybe_unused]] const auto w = write(rank_stderr, note.data(), note.size());
    }
    std::fflush(nullptr);
    rsph::Comm::abort(rc);
}

int rsph_main(int argc, char** argv) {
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
    bench->add_option("--kernel", bopt.kernel, "gaussian, cubic_spline, wendland_c2 or wendland_c4, at its own h_factor");
    bench->add_option("--steps", steps_text, "timed steps after one warm-up step (1 to 1e9)");
    bench->add_option("--threads", threads_text, threads_help);
    bench->add_flag("--jump", bopt.density_jump, "Sod-like density jump at mid-x instead of uniform density");
    bench->add_option("--pair-block", pair_block_text,
                      "particles per block of the pair forces' pair-once evaluation (>= 1, default 2048; results do not depend on it)");
    bench->add_option("--snapshot", bopt.snapshot, "also write the state after the steps into this file (an rsph snapshot)");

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
            std::fputs(rsph::io::describe_schemas_markdown(all_schemas(), shared_only).c_str(), stdout);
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
        if (!mass_text.empty()) positive_option("--mass", mass_text);
        return converge_command(case_file, sets, out, schemes, levels, mass_text, nthreads);
    } catch (const rsph::RunAlreadyComplete& done) {
        std::printf("rsph: %s\n", done.what());
        return 0;
    } catch (const ParamError& e) {
        std::cerr << "rsph: error: " << e.what() << "\n";
        return 2;
    } catch (const rsph::OtherRankFailed&) {
        return 1;  // rank 0 reports
    } catch (const std::bad_alloc&) {
        return one_rank_failed(out_of_memory(""));
    } catch (const std::length_error&) {
        return one_rank_failed(out_of_memory(": a size beyond what can be allocated"));
    } catch (const std::exception& e) {
        std::cerr << "rsph: error: " << e.what() << "\n";
        return one_rank_failed(1);
    }
}

// Under mpirun every rank runs the same command; rank 0 reports (the others' stdout and stderr
// are closed, since they would repeat it), and an error that only one rank meets stops them all.
int main(int argc, char** argv) {
    rsph::Comm::init(&argc, &argv);
    if (!rsph::Comm::world().root()) {
        rank_stderr = dup(STDERR_FILENO);
        if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) return 1;
    }
    const int rc = rsph_main(argc, argv);
    rsph::Comm::finalize();
    return rc;
}
