#pragma once
// The `shock_tube` case: its keys and how they become a ShockTubeSetup.
#include "cases/shock_tube.hpp"
#include "io/limits.hpp"
#include "io/params.hpp"

namespace rsph {

const io::Schema& shock_tube_schema();
// Semantic checks and the run's estimate (particles, memory, steps, snapshots) raise ParamError.
ShockTubeSetup shock_tube_from_params(const io::Params& p);
io::RunEstimate shock_tube_estimate(const io::Params& p, const ShockTubeSetup& s);

}  // namespace rsph
