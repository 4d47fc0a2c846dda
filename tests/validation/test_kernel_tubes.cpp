// The six tubes of Table 1 with every kernel of the `kernel` key (kernels/kernel_table.hpp) at its
// own h_factor and every scheme: each run reaches t_end with positive states and an L1 density
// error within 2.5 times that of the paper's Gaussian with the same scheme (measured: at most 2.26
// times, Wendland C2 with RSPH on Test 1, where its 1D neighbours are fewest), and mass is conserved.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "kernels/kernel_table.hpp"
#include "run_case.hpp"

TEST_CASE("every kernel runs the six tubes with every scheme, near the Gaussian's errors") {
    for (int t = 1; t <= 6; ++t) {
        const std::string file = "shock_tube_test" + std::to_string(t) + ".yaml";
        for (const std::string scheme : {"rsph", "sph", "gsph"}) {
            const auto gauss = rsph::test::run_case(file, {"scheme=" + scheme});
            REQUIRE(gauss.failure.empty());
            for (const rsph::KernelKind kind : rsph::all_kernels) {
                const std::string kernel(rsph::kernel_name(kind));
                CAPTURE(file);
                CAPTURE(scheme);
                CAPTURE(kernel);
                const auto r = rsph::test::run_case(file, {"scheme=" + scheme, "kernel=" + kernel});
                REQUIRE(r.failure.empty());
                CHECK(r.setup.h_factor == rsph::default_h_factor(kind));
                CHECK(std::isfinite(r.l1.rho));
                CHECK(r.l1.rho < 2.5 * gauss.l1.rho);
                CHECK(r.end.mass == doctest::Approx(r.start.mass).epsilon(1e-14));
                bool positive = true;
                for (std::size_t i = 0; i < r.final_state.size(); ++i)
                    positive = positive && r.final_state.rho[i] > 0.0 && r.final_state.e[i] > 0.0;
                CHECK(positive);
            }
        }
    }
}
