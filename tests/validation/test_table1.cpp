// The six shock tubes of Table 1 with every scheme: each runs to t_f and stays within an L1(rho)
// bound of the exact solution (eq. 34). Test 1's bounds are the targets of the core issue; the
// others are today's measured values (README table) plus 15%, so a regression shows. The README's
// two tables of these runs (Test 1's L1 of every field with the step counts, and L1(rho) of all
// six tests) must state what the runs give, to the digits they print.
#include <doctest/doctest.h>

#include <map>
#include <string>
#include <vector>

#include "readme.hpp"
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

    {  // README: L1(rho) of all six tests (cases/table1_all.sh)
        const auto rows = rsph::test::readme_table("### All six tests of Table 1 (Figs. 7-11)");
        REQUIRE(rows.size() == 6);
        for (int test = 1; test <= 6; ++test) {
            const auto& row = rows[static_cast<std::size_t>(test - 1)];
            REQUIRE(row.size() == 5);
            CHECK(row[0] == std::to_string(test));
            for (std::size_t k = 0; k < variants.size(); ++k) {
                const std::string variant = variants[k].name;
                CAPTURE(test);
                CAPTURE(variant);
                CHECK(row[k + 1] == rsph::test::decimals(5, results[test][variant].l1.rho));
            }
        }
    }
    {  // README: Test 1's L1 of every field and its steps (cases/test1_comparison.sh)
        const auto rows = rsph::test::readme_table("### Test 1 (Figs. 2-4)");
        const std::map<std::string, std::string> variant_of = {
            {"RSPH", "rsph"}, {"GSPH (order 1, HLLC)", "gsph"}, {"SPH (alpha=1, beta=2)", "sph"}};
        REQUIRE(rows.size() == variant_of.size());
        for (const auto& row : rows) {
            CAPTURE(row[0]);
            REQUIRE(variant_of.count(row[0]) == 1);
            REQUIRE(row.size() == 7);
            const auto& r = results[1][variant_of.at(row[0])];
            CHECK(row[1] == rsph::test::decimals(5, r.l1.rho));
            CHECK(row[2] == rsph::test::decimals(5, r.l1.v));
            CHECK(row[3] == rsph::test::decimals(5, r.l1.p));
            CHECK(row[4] == rsph::test::decimals(5, r.l1.e));
            CHECK(row[5] == std::to_string(r.steps));
        }
    }
}
