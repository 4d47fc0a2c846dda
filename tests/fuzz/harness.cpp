// rsph_fuzz: the deterministic mutation harness of tests/fuzz/targets.hpp.
//
//   rsph_fuzz TARGET [--corpus PATH]... [--replay DIR]... [--inputs N] [--seconds S] [--seed K]
//             [--timeout-ms MS] [--memory-mb MB] [--crash-dir DIR] [--verbose]
//   rsph_fuzz TARGET --dict        (the target's tokens as a libFuzzer dictionary)
//
// Replays every file of each --replay folder (the regression inputs), runs every seed (the files
// of each --corpus folder with the target's extension, or the named files), then mutates seeds
// until N inputs or S seconds, whichever comes first. Every input runs in a child process of its
// own, so a crash, a hang (more than MS of CPU time) or an allocation past MB is caught, reported
// with the input as hex, reduced and saved to DIR (one file per distinct failure). A mutated
// input that gives a verdict not seen before (a new error message, digits and quoted text
// aside) joins the seeds, so the search goes past the first check that refuses most inputs;
// --verbose prints each such verdict.
// Exit 0: every input passed; 1: a failure; 2: bad usage.
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mutate.hpp"
#include "targets.hpp"

namespace fs = std::filesystem;
using rsph::fuzz::Bytes;

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool sanitized = true;  // their shadow memory needs far more address space than any limit
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool sanitized = true;
#else
constexpr bool sanitized = false;
#endif
#else
constexpr bool sanitized = false;
#endif

struct Options {
    const rsph::fuzz::Target* target = nullptr;
    std::vector<fs::path> corpus, replay;
    std::size_t inputs = 2000;
    double seconds = 60;
    std::uint64_t seed = 1;
    long timeout_ms = 1000;
    long memory_mb = 2048;
    fs::path crash_dir;
    bool dict = false;
    bool verbose = false;
};

struct Outcome {
    bool pass = true;
    std::string verdict;  // the failure, or the pass's error message class (for the seeds' growth)
    std::string log;      // the child's stderr, on a failure
};

Bytes read_bytes(const fs::path& file) {
    std::ifstream is(file, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

std::string read_text(const fs::path& file) {
    const Bytes b = read_bytes(file);
    return std::string(b.begin(), b.end());
}

std::vector<fs::path> files_in(const fs::path& path, std::string_view extension) {
    std::vector<fs::path> out;
    if (fs::is_regular_file(path)) return {path};
    if (!fs::is_directory(path)) return out;
    for (const auto& e : fs::directory_iterator(path))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.' &&
            (extension.empty() || e.path().extension() == extension))
            out.push_back(e.path());
    std::sort(out.begin(), out.end());  // the same order everywhere
    return out;
}

// Runs one input in a child. The child reports its verdict through a pipe; a pass with an error
// message also reports the message's class, for the seeds' growth.
Outcome run_child(const Options& opt, const Bytes& input) {
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) throw std::runtime_error("pipe failed");
    const fs::path log_file = rsph::fuzz::scratch_dir() / "child.log";
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        close(pipe_fd[0]);
        if (FILE* f = std::freopen(log_file.c_str(), "w", stderr)) (void)f;
        if (!sanitized && opt.memory_mb > 0) {
            const rlim_t bytes = static_cast<rlim_t>(opt.memory_mb) << 20;
            rlimit lim{bytes, bytes};
            setrlimit(RLIMIT_AS, &lim);
        }
        // CPU time, so that the verdict does not depend on how busy the machine is; ten times
        // that in wall time for a child that waits without computing.
        itimerval t{};
        t.it_value.tv_sec = opt.timeout_ms / 1000;
        t.it_value.tv_usec = (opt.timeout_ms % 1000) * 1000;
        signal(SIGPROF, SIG_DFL);
        setitimer(ITIMER_PROF, &t, nullptr);
        t.it_value.tv_sec = opt.timeout_ms / 100;
        t.it_value.tv_usec = (opt.timeout_ms % 100) * 10000;
        signal(SIGALRM, SIG_DFL);
        setitimer(ITIMER_REAL, &t, nullptr);
        const auto v = rsph::fuzz::verdict(*opt.target, input.data(), input.size());
        const std::string msg = (v.pass ? "P" : "F") + v.text;
        std::size_t done = 0;
        while (done < msg.size()) {
            const ssize_t w = write(pipe_fd[1], msg.data() + done, msg.size() - done);
            if (w <= 0) break;
            done += static_cast<std::size_t>(w);
        }
        _exit(0);
    }
    close(pipe_fd[1]);
    std::string msg;
    char buf[4096];
    ssize_t r;
    while ((r = read(pipe_fd[0], buf, sizeof buf)) > 0) msg.append(buf, static_cast<std::size_t>(r));
    close(pipe_fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    Outcome o;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !msg.empty()) {
        o.pass = msg[0] == 'P';
        o.verdict = msg.substr(1);
    } else {
        o.pass = false;
        if (WIFSIGNALED(status) && WTERMSIG(status) == SIGPROF)
            o.verdict = "hang: more than " + std::to_string(opt.timeout_ms) + " ms of CPU time";
        else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
            o.verdict = "hang: more than " + std::to_string(10 * opt.timeout_ms) + " ms of wall time";
        else if (WIFSIGNALED(status))
            o.verdict = std::string("crash: signal ") + strsignal(WTERMSIG(status));
        else
            o.verdict = "exit status " + std::to_string(WEXITSTATUS(status)) + " (a sanitizer report?)";
    }
    if (!o.pass) {
        o.log = read_text(log_file);
        // A sanitizer's one-line summary names the kind of error: part of the failure's class.
        if (const std::size_t at = o.log.find("SUMMARY: "); at != std::string::npos && o.verdict.rfind("exit", 0) == 0)
            o.verdict += ": " + o.log.substr(at + 9, o.log.find('\n', at) - at - 9);
    }
    return o;
}

// The class of a verdict: digits and quoted text aside, so that one check is one class.
std::string verdict_class(const std::string& v) {
    std::string out;
    char quote = 0;
    for (char c : v) {
        if (quote) {
            if (c == quote) quote = 0;
            continue;
        }
        if (c == '\'' || c == '"') {
            quote = c;
            out += c;
            out += c;
        } else if (c >= '0' && c <= '9') {
            if (out.empty() || out.back() != '#') out += '#';
        } else {
            out += c;
        }
    }
    return out;
}

// The class of a failure, for reporting and saving one input each: the exception type (or
// crash, hang) and the start of its message, so that one parser's many messages are one class.
std::string failure_class(const std::string& v) {
    const std::string c = verdict_class(v);
    const std::size_t colon = c.find(": ");
    return colon == std::string::npos ? c : c.substr(0, std::min(c.size(), colon + 2 + 48));
}

std::string hex(const Bytes& b, std::size_t max = 2048) {
    std::ostringstream os;
    char line[128];
    for (std::size_t i = 0; i < std::min(b.size(), max); i += 16) {
        int n = std::snprintf(line, sizeof line, "  %06zx ", i);
        for (std::size_t j = i; j < i + 16; ++j)
            n += j < b.size() ? std::snprintf(line + n, sizeof line - n, " %02x", b[j])
                              : std::snprintf(line + n, sizeof line - n, "   ");
        n += std::snprintf(line + n, sizeof line - n, "  ");
        for (std::size_t j = i; j < std::min(i + 16, b.size()); ++j)
            line[n++] = b[j] >= 32 && b[j] < 127 ? static_cast<char>(b[j]) : '.';
        line[n] = 0;
        os << line << "\n";
    }
    if (b.size() > max) os << "  ... " << (b.size() - max) << " more bytes\n";
    return os.str();
}

std::uint64_t fnv1a(const Bytes& b) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (auto c : b) h = (h ^ c) * 0x100000001b3ULL;
    return h;
}

// Deletes chunks while the failure stays the same one (greedy, halving chunk sizes).
Bytes reduce(const Options& opt, Bytes input, const std::string& cls) {
    const bool slow = cls.rfind("hang", 0) == 0;
    std::size_t budget = slow ? 8 : 400;
    for (std::size_t chunk = std::max<std::size_t>(1, input.size() / 2); chunk >= 1 && budget; chunk /= 2) {
        for (std::size_t at = 0; at < input.size() && budget; --budget) {
            Bytes shorter = input;
            shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(at),
                          shorter.begin() + static_cast<std::ptrdiff_t>(std::min(input.size(), at + chunk)));
            const Outcome o = run_child(opt, shorter);
            if (!o.pass && failure_class(o.verdict) == cls)
                input = std::move(shorter);
            else
                at += chunk;
        }
        if (chunk == 1) break;
    }
    return input;
}

class Run {
public:
    explicit Run(const Options& opt) : opt_(opt) {}

    // Judges one input; a failure is reported (once per class) and saved.
    Outcome judge(const Bytes& input, const std::string& what) {
        ++count_;
        Outcome o = run_child(opt_, input);
        if (o.pass) return o;
        ++failures_;
        const std::string cls = failure_class(o.verdict);
        if (!failure_classes_.insert(cls).second) return o;
        std::cout << "FAIL " << opt_.target->name << " (" << what << "): " << o.verdict << "\n";
        if (!o.log.empty()) std::cout << "  stderr of the child:\n" << o.log.substr(0, 4000) << "\n";
        const Bytes small = what.rfind("mutation", 0) == 0 ? reduce(opt_, input, cls) : input;
        if (!opt_.crash_dir.empty()) {
            fs::create_directories(opt_.crash_dir);
            char name[64];
            std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(fnv1a(small)));
            const fs::path file = opt_.crash_dir / (std::string(name) + std::string(opt_.target->extension));
            std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(small.data()),
                                                        static_cast<std::streamsize>(small.size()));
            std::cout << "  input (" << small.size() << " bytes" << (small.size() < input.size() ? ", reduced" : "")
                      << ") saved to " << file.string() << "\n";
        }
        std::cout << hex(small) << std::flush;
        return o;
    }

    std::size_t count() const { return count_; }
    std::size_t failures() const { return failures_; }
    std::size_t distinct() const { return failure_classes_.size(); }

private:
    const Options& opt_;
    std::size_t count_ = 0, failures_ = 0;
    std::set<std::string> failure_classes_;
};

int usage(const char* why) {
    std::cerr << "rsph_fuzz: " << why
              << "\nusage: rsph_fuzz TARGET [--corpus PATH]... [--replay DIR]... [--inputs N] [--seconds S] "
                 "[--seed K] [--timeout-ms MS] [--memory-mb MB] [--crash-dir DIR] [--verbose] | TARGET --dict\ntargets:";
    for (const auto& t : rsph::fuzz::targets()) std::cerr << " " << t.name;
    std::cerr << "\n";
    return 2;
}

std::string dict_line(const std::string& token) {
    std::string s = "\"";
    char buf[8];
    for (unsigned char c : token) {
        if (c == '"' || c == '\\' || c < 32 || c >= 127) {
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            s += buf;
        } else {
            s += static_cast<char>(c);
        }
    }
    return s + "\"";
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    if (argc < 2) return usage("no target");
    opt.target = rsph::fuzz::find_target(argv[1]);
    if (!opt.target) return usage("unknown target");
    try {
        for (int i = 2; i < argc; ++i) {
            const std::string a = argv[i];
            const auto value = [&]() -> std::string {
                if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
                return argv[++i];
            };
            if (a == "--corpus") opt.corpus.emplace_back(value());
            else if (a == "--replay") opt.replay.emplace_back(value());
            else if (a == "--inputs") opt.inputs = std::stoull(value());
            else if (a == "--seconds") opt.seconds = std::stod(value());
            else if (a == "--seed") opt.seed = std::stoull(value());
            else if (a == "--timeout-ms") opt.timeout_ms = std::stol(value());
            else if (a == "--memory-mb") opt.memory_mb = std::stol(value());
            else if (a == "--crash-dir") opt.crash_dir = value();
            else if (a == "--dict") opt.dict = true;
            else if (a == "--verbose") opt.verbose = true;
            else throw std::invalid_argument("unknown option " + a);
        }
    } catch (const std::exception& e) {
        return usage(e.what());
    }
    const auto dictionary = opt.target->dictionary();
    if (opt.dict) {
        for (const auto& t : dictionary) std::cout << dict_line(t) << "\n";
        return 0;
    }
    const fs::path scratch = fs::temp_directory_path() / ("rsph_fuzz_" + std::to_string(getpid()));
    rsph::fuzz::set_scratch_dir(scratch);
    fs::create_directories(scratch);
    // Initialise the libraries (HDF5, yaml-cpp, the schemas) once, so that each child need not:
    // the empty input, here once it has passed in a child.
    static const std::uint8_t nothing[1] = {0};
    if (run_child(opt, {}).pass) (void)rsph::fuzz::verdict(*opt.target, nothing, 0);

    Run run(opt);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    std::size_t replayed = 0;
    for (const auto& dir : opt.replay)
        for (const auto& file : files_in(dir, {})) {
            run.judge(read_bytes(file), "regression " + file.filename().string());
            ++replayed;
        }
    std::vector<Bytes> pool;
    std::set<std::string> seen;
    std::size_t max_seed = 0;
    for (const auto& path : opt.corpus)
        for (const auto& file : files_in(path, opt.target->extension)) {
            Bytes b = read_bytes(file);
            const Outcome o = run.judge(b, "seed " + file.filename().string());
            seen.insert(verdict_class(o.verdict));
            max_seed = std::max(max_seed, b.size());
            pool.push_back(std::move(b));
        }
    const std::size_t seeds = pool.size();
    if (pool.empty()) pool.push_back({});
    rsph::fuzz::Mutator mutator(opt.seed, dictionary, std::max<std::size_t>(4096, 4 * max_seed));
    std::size_t mutated = 0, added = 0;
    const double mutation_start = elapsed();
    while (mutated < opt.inputs && elapsed() < opt.seconds) {
        const Bytes& base = pool[mutator.rng().below(pool.size())];
        const Bytes input = mutator.mutate(base, pool);
        const Outcome o = run.judge(input, "mutation " + std::to_string(mutated));
        ++mutated;
        if (o.pass && pool.size() < 4096 && seen.insert(verdict_class(o.verdict)).second) {
            pool.push_back(input);
            ++added;
            if (opt.verbose) std::cout << "new verdict: " << (o.verdict.empty() ? "(read)" : o.verdict) << "\n";
        }
    }
    const double t = elapsed() - mutation_start;
    std::cout << "fuzz " << opt.target->name << ": " << replayed << " regression inputs, " << seeds << " seeds, "
              << mutated << " mutated inputs in " << t << " s (" << (t > 0 ? static_cast<double>(mutated) / t : 0.0)
              << " inputs/s), " << added << " seeds added; " << run.failures() << " failures ("
              << run.distinct() << " distinct)\n";
    std::error_code ec;
    fs::remove_all(scratch, ec);
    return run.failures() ? 1 : 0;
}
