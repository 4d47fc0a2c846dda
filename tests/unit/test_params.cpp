// Case files (io/params): a valid shock_tube file resolves every default; each bad input is one
// ParamError naming the key and the file; --set overrides win over the file; semantic checks of
// shock_tube_from_params; to_json gives typed values.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "cases/scheme_keys.hpp"
#include "cases/shock_tube_case.hpp"
#include "io/params.hpp"

using namespace rsph;
using io::ParamError;

namespace {

// A time bound of the plain build, widened for the sanitizer builds (TSan runs parsing 5-15x
// slower), which check what runs, not how fast.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr double sanitizer_slowdown = 10.0;
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer)
constexpr double sanitizer_slowdown = 10.0;
#else
constexpr double sanitizer_slowdown = 1.0;
#endif
#else
constexpr double sanitizer_slowdown = 1.0;
#endif

const char* const source = "cases/test1_variant.yaml";

const io::Schema& schema_for(const std::string& name, const std::string& src) {
    if (name == "shock_tube") return shock_tube_schema();
    throw ParamError(src + ": key 'case': unknown case '" + name + "'");
}

const std::string test1 = R"(# Table 1, Test 1
case: shock_tube
description: "Test 1"
gamma: 1.4
left:  {rho: 1.0, p: 1.0, v: 0}
right: {rho: 0.25, p: 0.1795, v: 0}
x_min: -0.4
x_max: 0.4
x_interface: 0.0
mass: 0.003
t_end: 0.17
boundary: far_field
)";

io::Params parse(const std::string& text, const std::vector<std::string>& sets = {}) {
    return io::params_from_text(text, source, sets, schema_for);
}

// Replace the line starting with `prefix` (e.g. "mass:") by `line`; empty `line` deletes it.
std::string with_line(const std::string& prefix, const std::string& line) {
    std::string out;
    std::size_t pos = 0;
    bool found = false;
    while (pos < test1.size()) {
        const std::size_t end = test1.find('\n', pos);
        const std::string l = test1.substr(pos, end - pos);
        if (l.rfind(prefix, 0) == 0) {
            found = true;
            if (!line.empty()) out += line + "\n";
        } else {
            out += l + "\n";
        }
        pos = end + 1;
    }
    REQUIRE(found);
    return out;
}

// The error message of parsing `text` (with `sets`); fails the test if nothing is thrown.
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
    try {
        parse(text, sets);
    } catch (const ParamError& e) {
        return e.what();
    }
    FAIL("no ParamError");
    return {};
}

void check_names(const std::string& msg, const std::string& key) {
    CAPTURE(msg);
    CHECK(msg.find(source) != std::string::npos);
    CHECK(msg.find("'" + key + "'") != std::string::npos);
}

}  // namespace

TEST_CASE("params: a valid Test-1 file resolves every key, with defaults") {
    const auto p = parse(test1);
    CHECK(p.source == source);
    // every schema key is resolved
    for (const auto& k : shock_tube_schema().keys) {
        CAPTURE(k.path);
        CHECK(p.values.count(k.path) == 1);
    }
    CHECK(p.values.size() == shock_tube_schema().keys.size());
    CHECK(p.string("case") == "shock_tube");
    CHECK(p.real("left.rho") == 1.0);
    CHECK(p.real("right.p") == 0.1795);
    CHECK(p.real("mass") == 0.003);
    CHECK(p.real("t_end") == 0.17);
    // defaults
    CHECK(p.string("scheme") == "rsph");
    CHECK(p.string("riemann") == "hllc");
    CHECK(p.string("integrator") == "auto");
    CHECK(p.real("cfl") == 0.25);
    CHECK(p.string("h_factor") == "auto");
    CHECK(p.string("kernel") == "gaussian");
    CHECK(h_factor_of(p) == 0.9);  // the Gaussian's own
    CHECK_THROWS_AS(p.real("h_factor"), std::logic_error);
    CHECK(p.real("h_tolerance") == 1e-10);
    CHECK(p.integer("h_max_iterations") == 60);
    CHECK(p.real("rsph.sample_range") == 0.6);
    CHECK(p.real("sph.alpha") == 1.0);
    CHECK(p.integer("gsph.order") == 1);
    CHECK(p.real("output.interval") == 0.0);
    // which keys the file gave
    CHECK(p.explicitly_set("mass"));
    CHECK(p.explicitly_set("left.rho"));
    CHECK_FALSE(p.explicitly_set("scheme"));
    CHECK_FALSE(p.explicitly_set("cfl"));

    const auto setup = shock_tube_from_params(p);
    CHECK(setup.left.rho == 1.0);
    CHECK(setup.right.rho == 0.25);
    CHECK(setup.x_interface == 0.0);
    CHECK(setup.h_factor == 0.9);
    const auto d = density_from_params(p);
    CHECK(d.h_factor == 0.9);
    CHECK(d.max_iterations == 60);
}

TEST_CASE("params: every bad input is a ParamError naming the key and the file") {
    struct Bad {
        const char* what;
        std::string text;
        const char* key;
    };
    const std::vector<Bad> cases = {
        {"unknown key", test1 + "colour: blue\n", "colour"},
        {"unknown nested key", test1 + "sph: {alpha: 1, gamma: 2}\n", "sph.gamma"},
        {"missing required key", with_line("left:", "left: {p: 1.0, v: 0}"), "left.rho"},
        {"missing t_end", with_line("t_end:", ""), "t_end"},
        {"wrong type", with_line("mass:", "mass: abc"), "mass"},
        {"wrong integer", test1 + "h_max_iterations: 2.5\n", "h_max_iterations"},
        {"non-positive density", with_line("left:", "left: {rho: -1, p: 1.0, v: 0}"), "left.rho"},
        {"zero density", with_line("right:", "right: {rho: 0, p: 0.1795, v: 0}"), "right.rho"},
        {"non-positive pressure", with_line("right:", "right: {rho: 0.25, p: -0.1, v: 0}"), "right.p"},
        {"zero pressure", with_line("left:", "left: {rho: 1.0, p: 0, v: 0}"), "left.p"},
        {"t_end 0", with_line("t_end:", "t_end: 0"), "t_end"},
        {"negative t_end", with_line("t_end:", "t_end: -1"), "t_end"},
        {"unknown scheme", test1 + "scheme: foo\n", "scheme"},
        {"unknown riemann solver", test1 + "riemann: godunov\n", "riemann"},
        {"cfl above 1", test1 + "cfl: 1.5\n", "cfl"},
        {"not a number", with_line("x_max:", "x_max: nan"), "x_max"},
        {"a list", with_line("gamma:", "gamma: [1.4, 1.67]"), "gamma"},
        {"unknown boundary", with_line("boundary:", "boundary: reflective"), "boundary"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.what);
        check_names(error_of(c.text), c.key);
    }
}

TEST_CASE("params: the message says what is wrong") {
    CHECK(error_of(with_line("mass:", "mass: abc")).find("abc") != std::string::npos);
    CHECK(error_of(test1 + "scheme: foo\n").find("rsph") != std::string::npos);  // lists the choices
    CHECK(error_of(with_line("left:", "left: {p: 1.0, v: 0}")).find("missing") != std::string::npos);
}

TEST_CASE("params: a missing or unknown case") {
    check_names(error_of(with_line("case:", "")), "case");
    check_names(error_of(with_line("case:", "case: blast_wave")), "case");
}

TEST_CASE("params: --set overrides win over the file") {
    const auto p = parse(test1, {"mass=0.01", "left.rho=2.5", "scheme=gsph", "gsph.order=2", "riemann=roe"});
    CHECK(p.real("mass") == 0.01);
    CHECK(p.real("left.rho") == 2.5);
    CHECK(p.real("left.p") == 1.0);  // the rest of the map is untouched
    CHECK(p.string("scheme") == "gsph");
    CHECK(p.integer("gsph.order") == 2);
    CHECK(p.string("riemann") == "roe");
    CHECK(p.explicitly_set("scheme"));
    // the last of repeated overrides wins
    CHECK(parse(test1, {"cfl=0.3", "cfl=0.5"}).real("cfl") == 0.5);
    // overrides are validated like the file
    check_names(error_of(test1, {"left.rho=-3"}), "left.rho");
    check_names(error_of(test1, {"t_end=0"}), "t_end");
}

TEST_CASE("params: an override with an unknown key throws") {
    check_names(error_of(test1, {"left.density=1"}), "left.density");
    check_names(error_of(test1, {"nonsense=1"}), "nonsense");
    // not key=value at all
    const std::string msg = error_of(test1, {"mass"});
    CHECK(msg.find(source) != std::string::npos);
    CHECK(msg.find("mass") != std::string::npos);
    CHECK(error_of(test1, {"=3"}).find(source) != std::string::npos);
}

TEST_CASE("params: shock_tube_from_params rejects inconsistent geometry") {
    for (const char* x : {"0.5", "-0.4", "0.4", "-2"}) {
        CAPTURE(x);
        const auto p = parse(test1, {std::string("x_interface=") + x});
        try {
            shock_tube_from_params(p);
            FAIL("no ParamError");
        } catch (const ParamError& e) {
            check_names(e.what(), "x_interface");
        }
    }
    const auto swapped = parse(test1, {"x_min=0.4", "x_max=-0.4"});
    CHECK_THROWS_AS(shock_tube_from_params(swapped), ParamError);
    const auto coarse = parse(test1, {"mass=0.5"});
    try {
        shock_tube_from_params(coarse);
        FAIL("no ParamError");
    } catch (const ParamError& e) {
        check_names(e.what(), "mass");
    }
}

TEST_CASE("params: to_json gives typed values") {
    const auto p = parse(test1, {"rsph.seed=7"});
    const auto j = p.to_json(shock_tube_schema());
    CHECK(j.size() == shock_tube_schema().keys.size());
    CHECK(j.at("mass").is_number_float());
    CHECK(j.at("mass").get<double>() == 0.003);
    CHECK(j.at("cfl").is_number_float());
    CHECK(j.at("left.v").is_number_float());  // "0" in the file, a real key: a float
    CHECK(j.at("left.v").get<double>() == 0.0);
    CHECK(j.at("h_max_iterations").is_number_integer());
    CHECK(j.at("h_max_iterations").get<long>() == 60);
    CHECK(j.at("rsph.seed").get<long>() == 7);
    CHECK(j.at("gsph.order").is_number_integer());
    CHECK(j.at("scheme").is_string());
    CHECK(j.at("scheme").get<std::string>() == "rsph");
    CHECK(j.at("description").get<std::string>() == "Test 1");
    for (const auto& k : shock_tube_schema().keys) {
        CAPTURE(k.path);
        const auto& v = j.at(k.path);
        switch (k.type) {
            case io::KeyType::real: CHECK((v.is_number_float() || (k.word && v == *k.word))); break;
            case io::KeyType::integer: CHECK(v.is_number_integer()); break;
            case io::KeyType::string: CHECK(v.is_string()); break;
            case io::KeyType::boolean: CHECK(v.is_boolean()); break;
        }
    }
}

TEST_CASE("params: a key given twice is an error, also as nested and dotted forms") {
    const std::string twice = error_of(test1 + "gamma: 1.4\ngamma: 1.3\n");
    CHECK(twice.find("'gamma'") != std::string::npos);
    CHECK(twice.find("more than once") != std::string::npos);
    const std::string mixed = error_of(test1 + "left.rho: 5\n");
    CHECK(mixed.find("'left.rho'") != std::string::npos);
    CHECK(mixed.find(source) != std::string::npos);
}

TEST_CASE("params: the Markdown key table has one row per key, shared keys once, bounds and defaults as the schema has them") {
    io::Schema a, b;
    a.name = "a";
    b.name = "b";
    a.keys.push_back(io::key("case", io::KeyType::string, std::nullopt, "case type").one_of({"a"}));
    b.keys.push_back(io::key("case", io::KeyType::string, std::nullopt, "case type").one_of({"b"}));
    for (auto* s : {&a, &b}) s->keys.push_back(io::key("cfl", io::KeyType::real, "0.25", "x | y").greater_than(0.0).at_most(1.0));
    a.keys.push_back(io::key("mass", io::KeyType::real, std::nullopt, "particle mass").greater_than(0.0));
    const std::string all = io::describe_schemas_markdown({&a, &b});
    CHECK(all == "| key | case | default | allowed | meaning |\n|---|---|---|---|---|\n"
                 "| `case` | a | required | a | case type |\n"
                 "| `case` | b | required | b | case type |\n"
                 "| `cfl` | all | 0.25 | > 0, <= 1 | x \\| y |\n"
                 "| `mass` | a | required | > 0 | particle mass |\n");
    CHECK(io::describe_schemas_markdown({&a, &b}, true) ==
          "| key | case | default | allowed | meaning |\n|---|---|---|---|---|\n| `cfl` | all | 0.25 | > 0, <= 1 | x \\| y |\n");
}

TEST_CASE("params: ranges refuse what would hang or wrap, integers before they are narrowed") {
    struct Bad {
        const char* set;
        const char* key;
        const char* says;
    };
    for (const Bad& c : {Bad{"h_factor=1e6", "h_factor", "must be <= 3"}, Bad{"h_factor=1e-300", "h_factor", "must be >= 0.6"},
                         Bad{"h_max_iterations=4294967296", "h_max_iterations", "must be <= 1000 (got 4294967296)"},
                         Bad{"h_max_iterations=99999999999999999999", "h_max_iterations", "expected an integer"},
                         Bad{"rsph.sample_range=1.5", "rsph.sample_range", "must be <= 1"},
                         Bad{"cfl=0", "cfl", "must be > 0"}, Bad{"gamma=11", "gamma", "must be <= 10"},
                         Bad{"h_tolerance=0.5", "h_tolerance", "must be <= 0.1"}, Bad{"sph.alpha=100", "sph.alpha", "must be <= 10"},
                         Bad{"sph.eta=2", "sph.eta", "must be <= 1"}, Bad{"output.interval=-1", "output.interval", "must be >= 0"},
                         Bad{"limits.max_particles=5e9", "limits.max_particles", "must be <= 4294967295"},
                         Bad{"x_max=inf", "x_max", "expected a number"},
                         Bad{"h_factor=Auto", "h_factor", "expected a number"},
                         Bad{"kernel=quintic", "kernel", "unknown value 'quintic'"}}) {
        CAPTURE(c.set);
        const std::string msg = error_of(test1, {c.set});
        check_names(msg, c.key);
        CHECK(msg.find(c.says) != std::string::npos);
    }
    // the ends of the ranges are allowed
    for (const char* set : {"h_factor=0.6", "h_factor=3", "h_factor=auto", "h_max_iterations=1000", "cfl=1", "rsph.sample_range=0"}) {
        CAPTURE(set);
        CHECK_NOTHROW(parse(test1, {set}));
    }
}

TEST_CASE("params: the numerical keys have a range, and --help and the key table state it") {
    for (const char* path : {"gamma", "cfl", "h_factor", "h_tolerance", "h_max_iterations", "sph.alpha", "sph.beta", "sph.eta",
                             "rsph.sample_range", "limits.max_particles"}) {
        CAPTURE(path);
        const io::KeySpec* k = shock_tube_schema().find(path);
        REQUIRE(k);
        CHECK(k->min);
        CHECK(k->max);
    }
    const std::string help = io::describe_schema(shock_tube_schema());
    CHECK(help.find("  h_factor (a number) = auto  (>= 0.6, <= 3, or auto)\n") != std::string::npos);
    CHECK(help.find("  h_max_iterations (an integer) = 60  (>= 1, <= 1000)\n") != std::string::npos);
    CHECK(help.find("  limits.max_particles (a number) = 5e7  (>= 8, <= 4294967295)\n") != std::string::npos);
    const std::string table = io::describe_schemas_markdown({&shock_tube_schema()});
    CHECK(table.find("| `h_factor` | all | auto | >= 0.6, <= 3, or auto |") != std::string::npos);
}

TEST_CASE("params: the parser refuses an alias bomb at once, and files over 1 MiB") {
    // 41 levels of maps aliasing the level below twice: 1.1 KB that flattens to 2^40 keys
    const std::filesystem::path bomb = std::filesystem::path(RSPH_SOURCE_DIR) / "tests" / "unit" / "alias_bomb.yaml";
    CHECK(std::filesystem::file_size(bomb) < 1400);  // with its two comment lines
    const auto t0 = std::chrono::steady_clock::now();
    std::string msg;
    try {
        io::read_yaml_flat(bomb);
    } catch (const ParamError& e) {
        msg = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(msg == bomb.string() + ": more than 100000 keys and values once its YAML aliases are expanded");
    CHECK(seconds < sanitizer_slowdown * 0.5);
    // a long value repeated through aliases: the flattened text is bounded too
    std::string wide = "case: shock_tube\nbase: &b {k: " + std::string(200000, 'v') + "}\n";
    for (int i = 0; i < 40; ++i) {
        wide += 'c';
        wide += std::to_string(i);
        wide += ": *b\n";
    }
    CHECK(error_of(wide).find("more than 4 MiB of keys and values once its YAML aliases are expanded") != std::string::npos);
    // an anchor and an alias as a case file might use them are read as before
    std::string twin = with_line("left:", "left: &s {rho: 1.0, p: 1.0, v: 0}");
    const std::string right = "right: {rho: 0.25, p: 0.1795, v: 0}";
    twin.replace(twin.find(right), right.size(), "right: *s");
    const auto p = parse(twin);
    CHECK(p.real("right.rho") == 1.0);
    CHECK(p.real("right.p") == 1.0);
    // a file over 1 MiB is not read
    const std::string big = test1 + "# " + std::string(1 << 20, 'x') + "\n";
    CHECK(error_of(big).find("bytes, more than the 1 MiB a case file may have") != std::string::npos);
}

TEST_CASE("params: a message that quotes control characters of the input stays one line") {
    CHECK(std::string(ParamError("f.yaml: bad 'a\nb\tc\x01'").what()) == "f.yaml: bad 'a\\nb\\tc\\x01'");
    CHECK_THROWS_WITH_AS(io::params_from_text(std::string("ls\0\n", 4), source, {}, schema_for),
                         doctest::Contains("not valid YAML"), ParamError);
    try {
        io::params_from_text(std::string("ls\0\n", 4), source, {}, schema_for);
    } catch (const ParamError& e) {
        CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
}

TEST_CASE("params: h_factor auto is the kernel's own; a number overrides it") {
    const auto p = [](std::vector<std::string> sets) { return parse(test1, sets); };
    for (const rsph::KernelKind kind : rsph::all_kernels) {
        const std::string name(rsph::kernel_name(kind));
        CAPTURE(name);
        CHECK(h_factor_of(p({"kernel=" + name})) == rsph::default_h_factor(kind));
        CHECK(h_factor_of(p({"kernel=" + name, "h_factor=1.7"})) == 1.7);
        CHECK(support_factor_of(p({"kernel=" + name})) == rsph::support_factor(kind));
    }
    CHECK(rsph::default_h_factor(rsph::KernelKind::gaussian) == 0.9);  // the paper's
    CHECK(rsph::parse_kernel_kind("wendland_c2") == rsph::KernelKind::wendland_c2);
    CHECK(!rsph::parse_kernel_kind("Wendland_C2"));
    // a resolved file records the word, so that a restart compares it as given
    CHECK(p({}).to_json(shock_tube_schema()).at("h_factor") == "auto");
}

TEST_CASE("params: a step context takes every physics default from the schema, and has none of its own") {
    const rsph::StepContext<1> bare;  // NaN until the keys set it (core/unset.hpp)
    CHECK(std::isnan(bare.cfl));
    CHECK(std::isnan(bare.scheme.gamma));
    CHECK(std::isnan(bare.scheme.gradient_scale));
    CHECK(std::isnan(bare.scheme.rsph.sample_range));
    CHECK(std::isnan(bare.density.h_factor));
    const auto ctx = rsph::make_context<1>(rsph::shared_params());
    const io::Schema& schema = shock_tube_schema();
    const auto schema_real = [&](const char* key) { return std::stod(*schema.find(key)->default_value); };
    CHECK(ctx.cfl == schema_real("cfl"));
    CHECK(ctx.scheme.gamma == schema_real("gamma"));
    CHECK(ctx.eos().gamma == ctx.scheme.gamma);  // one gamma
    CHECK(ctx.scheme.sph.alpha == schema_real("sph.alpha"));
    CHECK(ctx.scheme.rsph.sample_range == schema_real("rsph.sample_range"));
    CHECK(ctx.density.tolerance == schema_real("h_tolerance"));
    CHECK(ctx.density.h_factor == rsph::GaussianKernel<1>::default_h_factor);  // h_factor: auto
    CHECK(ctx.scheme.gradient_scale == 1.0 / rsph::lattice_ratios<rsph::GaussianKernel<1>>(0.9).gradient);  // calibrated
    CHECK(rsph::make_context<1>(rsph::shared_params({"kernel_gradient=plain"})).scheme.gradient_scale == 1.0);
    CHECK(rsph::make_context<1>(rsph::shared_params({"gamma=1.6667"})).eos().gamma == 1.6667);
}
