#pragma once
// The simulation box: bounds and, per axis, whether it wraps. Minimum-image displacements are
// exactly antisymmetric (d(a, b) == -d(b, a) bitwise), which the pair symmetry relies on.
#include <array>
#include <cmath>

#include "core/vec.hpp"

namespace rsph {

template <int D>
struct Box {
    Vec<D> lo = Vec<D>::Zero();
    Vec<D> hi = Vec<D>::Ones();
    std::array<bool, D> periodic{};


    bool any_periodic() const {
        for (bool p : periodic)
            if (p) return true;
        return false;
    }

    // x_a - x_b, wrapped to the nearest image on periodic axes. Positions lie in [lo, hi), so one
    // shift by L suffices; the branches are mirror images, keeping the result exactly antisymmetric.
    Vec<D> displacement(const Vec<D>& xa, const Vec<D>& xb) const {
        Vec<D> d = xa - xb;
        for (int k = 0; k < D; ++k) {
            if (!periodic[k]) continue;
            const double L = hi[k] - lo[k];
            if (d[k] > 0.5 * L)
                d[k] -= L;
            else if (d[k] < -0.5 * L)
                d[k] += L;
        }
        return d;
    }

    // Put a position back into [lo, hi) on periodic axes.
    Vec<D> wrap(Vec<D> x) const {
        for (int k = 0; k < D; ++k) {
            if (!periodic[k]) continue;
            const double L = hi[k] - lo[k];
            x[k] -= L * std::floor((x[k] - lo[k]) / L);
            if (x[k] >= hi[k]) x[k] -= L;  // floor rounding at the upper edge
        }
        return x;
    }
};

}  // namespace rsph
