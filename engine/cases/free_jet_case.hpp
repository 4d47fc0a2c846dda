#pragma once
// The `free_jet` case: its keys and how they become a FreeJetSetup.
#include "cases/free_jet.hpp"
#include "io/limits.hpp"
#include "io/params.hpp"

namespace rsph {

const io::Schema& free_jet_schema();
// Semantic checks and the run's estimate (particles, memory, steps, snapshots) raise ParamError.
FreeJetSetup free_jet_from_params(const io::Params& p);
io::RunEstimate free_jet_estimate(const io::Params& p, const FreeJetSetup& s);

}  // namespace rsph
