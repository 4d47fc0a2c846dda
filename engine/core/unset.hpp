#pragma once
// The value of a physics parameter before the case's keys set it (make_context(),
// cases/scheme_keys.hpp, with the defaults of the schema): NaN, so that a context built past the
// schema gives NaN results instead of quietly using a second set of defaults.
#include <limits>

namespace rsph {

inline constexpr double unset_parameter = std::numeric_limits<double>::quiet_NaN();

}  // namespace rsph
