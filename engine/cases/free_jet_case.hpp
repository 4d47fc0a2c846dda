#pragma once
// The `free_jet` case: its keys and how they become a FreeJetSetup.
#include "cases/free_jet.hpp"
#include "io/params.hpp"

namespace rsph {

const io::Schema& free_jet_schema();
FreeJetSetup free_jet_from_params(const io::Params& p);  // semantic checks raise ParamError

}  // namespace rsph
