#pragma once
// Struct-of-arrays particle storage. Each stage touches only the arrays it needs, so fields are
// separate vectors rather than one particle struct. The count may change (inlets, outlets):
// `resize`, `append` and `compact` keep every array in step.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace rsph {

// Fluid particles evolve; the stages know only them and ghosts, whose state and motion (vhalf)
// the case's boundary layer sets (graph/step_context.hpp). The ghosts' kinds are those of the
// boundary types in boundary/: boundary particles carry a prescribed state and move with their
// own velocity (a tube's far-field ends); inlet particles are a velocity inlet's reservoir and
// become fluid when they cross into the domain (boundary/velocity_inlet.hpp); wall ghosts stay
// put and take the fluid's state mirrored (boundary/wall_states.hpp); outlet ghosts hold the
// ambient pressure and move with the gas (boundary/outlet_buffer.hpp).
enum class ParticleKind : std::uint8_t { fluid = 0, boundary = 1, inlet = 2, wall = 3, outlet = 4 };

template <int D>
struct Particles {
    static constexpr int dimension = D;

    // state
    std::vector<Vec<D>> x;         // position
    std::vector<Vec<D>> v;         // velocity
    std::vector<double> m;         // mass
    std::vector<double> rho;       // density (summation, eq. 8)
    std::vector<double> p;         // pressure
    std::vector<double> e;         // specific internal energy
    std::vector<double> h;         // smoothing length
    std::vector<double> dhdt;      // rate of h over the last step: predicts h after a move (stages/density.hpp)
    std::vector<double> c;         // sound speed
    std::vector<std::uint64_t> id;  // unique, stable identifier
    std::vector<ParticleKind> kind;
    std::vector<std::int32_t> origin;  // where the gas came from (0 ambient/initial, 1 inlet)

    // rates, written by the pair-flux accumulation
    std::vector<Vec<D>> a;     // acceleration
    std::vector<double> dedt;  // internal-energy rate
    std::vector<Vec<D>> vhalf;  // time-centred velocity of eq. (25), used to move the particle

    // Bumped whenever particles are removed or reordered (or resized): index-based structures
    // built before (neighbour lists) are then stale. Appending keeps every index: structures
    // that know fewer particles than size() may be extended (neighbours/candidates.hpp).
    std::uint64_t generation = 0;

    std::size_t size() const { return x.size(); }

    template <class F>
    void for_each_array(F&& f) {
        f(x); f(v); f(m); f(rho); f(p); f(e); f(h); f(dhdt); f(c); f(id); f(kind); f(origin);
        f(a); f(dedt); f(vhalf);
    }
    // The arrays' names in for_each_array's order (a checkpoint's sections, io/checkpoint.hpp).
    static constexpr std::array<const char*, 15> array_names{"x", "v", "m", "rho", "p", "e", "h", "dhdt", "c",
                                                             "id", "kind", "origin", "a", "dedt", "vhalf"};

    void resize(std::size_t n) {
        for_each_array([n](auto& arr) { arr.resize(n); });
        ++generation;
    }

    // Append one particle with its state; rates start at zero.
    std::size_t append(const Vec<D>& pos, const Vec<D>& vel, double mass, double density,
                       double pressure, double energy, double smoothing, std::uint64_t ident,
                       ParticleKind k, std::int32_t orig = 0) {
        const std::size_t i = size();
        for_each_array([i](auto& arr) { arr.resize(i + 1); });
        x[i] = pos; v[i] = vel; m[i] = mass; rho[i] = density; p[i] = pressure; e[i] = energy;
        h[i] = smoothing; dhdt[i] = 0.0; c[i] = 0.0; id[i] = ident; kind[i] = k; origin[i] = orig;
        a[i].setZero(); dedt[i] = 0.0; vhalf[i] = vel;
        return i;
    }

    // Remove every particle with remove[i] != 0 in one stable pass over the arrays
    // (no pass per deletion). Returns the number removed.
    std::size_t compact(const std::vector<std::uint8_t>& remove) {
        const std::size_t n = size();
        std::vector<std::size_t> keep;
        keep.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            if (!remove[i]) keep.push_back(i);
        if (keep.size() == n) return 0;
        ++generation;
        for_each_array([&keep](auto& arr) {
            for (std::size_t j = 0; j < keep.size(); ++j) arr[j] = arr[keep[j]];
            arr.resize(keep.size());
        });
        return n - keep.size();
    }
};

}  // namespace rsph
