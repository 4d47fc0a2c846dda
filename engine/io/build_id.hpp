#pragma once
// The GNU build ID of the running program (the linker's hash of the executable, `readelf -n`), as
// hex; "unknown" where the program carries none. Checkpoints and summary.json record it: a run
// continues bitwise as if uninterrupted only on the build that wrote its checkpoint (a different
// compiler, flag or commit may change round-off), so a continued run can say when it is not.
#include <string>

namespace rsph::io {

const std::string& build_id();

}  // namespace rsph::io
