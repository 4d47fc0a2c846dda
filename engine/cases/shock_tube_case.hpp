#pragma once
// The `shock_tube` case: its keys and how they become a ShockTubeSetup.
#include "cases/shock_tube.hpp"
#include "io/params.hpp"

namespace rsph {

const io::Schema& shock_tube_schema();
ShockTubeSetup shock_tube_from_params(const io::Params& p);  // semantic checks raise ParamError

}  // namespace rsph
