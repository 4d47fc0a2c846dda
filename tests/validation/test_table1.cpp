// The six shock tubes of Table 1 with every scheme: each runs to t_f and stays within an L1(rho)
// bound of the exact solution (eq. 34). Test 1's bounds are the targets of the core issue; the
// others are measured values plus 15%, so a regression shows. The record the tables of these runs
// are rendered from (cases/results/shock_tubes.json, python3 cases/shock_tube_results.py) must
// hold what the runs give: every field's L1 to the five decimals the tables print, and the steps.
#include <doctest/doctest.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "records.hpp"
#include "run_case.hpp"

namespace {

struct Variant {
    const char* name;
    std::vector<std::string> sets;
};

const std::vector<Variant> variants = {
    {"rsph", {"scheme=rsph"}},
    {"sph", {"scheme=sph"}},
    {"gsph", {"scheme=gsph", "gsph.order=1", "riemann=hllc"}},
    {"gsph2", {"scheme=gsph", "gsph.order=2", "riemann=hllc"}},
};

// bound[test][variant]
const std::map<int, std::map<std::string, double>> bound = {
    {1, {{"rsph", 0.00500}, {"sph", 0.00600}, {"gsph", 0.0150}, {"gsph2", 0.00610}}},
    {2, {{"rsph", 0.00553}, {"sph", 0.00792}, {"gsph", 0.0146}, {"gsph2", 0.00849}}},
    {3, {{"rsph", 0.00743}, {"sph", 0.00784}, {"gsph", 0.0213}, {"gsph2", 0.0136}}},
    {4, {{"rsph", 0.0494}, {"sph", 0.0521}, {"gsph", 0.0553}, {"gsph2", 0.0494}}},
    {5, {{"rsph", 0.00511}, {"sph", 0.0035}, {"gsph", 0.00698}, {"gsph2", 0.00442}}},
    {6, {{"rsph", 0.0775}, {"sph", 0.0747}, {"gsph", 0.0921}, {"gsph2", 0.0624}}},
};

}  // namespace

TEST_CASE("Table 1: all six shock tubes, every scheme, L1(rho) against the exact solution") {
    std::map<int, std::map<std::string, rsph::ShockTubeResult>> results;
    for (int test = 1; test <= 6; ++test) {
        for (const auto& v : variants) {
            const std::string file = "shock_tube_test" + std::to_string(test) + ".yaml";
            CAPTURE(file);
            const std::string variant = v.name;
            CAPTURE(variant);
            const auto r = rsph::test::run_case(file, v.sets);
            REQUIRE_MESSAGE(r.failure.empty(), r.failure);
            CHECK(r.time == rsph::test::case_params(file, {}).real("t_end"));  // lands exactly on t_f
            MESSAGE("Test " << test << " " << variant << ": L1(rho) = " << r.l1.rho);
            CHECK(r.l1.rho <= bound.at(test).at(v.name));
            CHECK(r.l1.rho > 0.0);
            results[test][variant] = r;
        }
    }

    // The record: the same runs through the command line (cases/shock_tube_results.py).
    const auto record = rsph::test::read_record("shock_tubes.json");
    using rsph::test::decimals;
    for (int test = 1; test <= 6; ++test)
        for (const auto& v : variants) {
            const std::string variant = v.name;
            CAPTURE(test);
            CAPTURE(variant);
            const auto& rec = record.at("tests").at(std::to_string(test)).at(variant);
            const auto& r = results[test][variant];
            CHECK(decimals(5, r.l1.rho) == decimals(5, rec.at("l1").at("rho").get<double>()));
            CHECK(decimals(5, r.l1.v) == decimals(5, rec.at("l1").at("v").get<double>()));
            CHECK(decimals(5, r.l1.p) == decimals(5, rec.at("l1").at("p").get<double>()));
            CHECK(decimals(5, r.l1.e) == decimals(5, rec.at("l1").at("e").get<double>()));
            CHECK(r.steps == rec.at("steps").get<std::uint64_t>());
            CHECK(record.at("variants").at(variant).get<std::vector<std::string>>() == v.sets);  // the same runs
        }
}
