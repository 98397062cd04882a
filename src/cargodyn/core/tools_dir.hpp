// Where the figure scripts are (tools/*.py, run with Debian's python3).
#pragma once

#include <filesystem>

namespace cargodyn {

/// $CARGODYN_TOOLS_DIR, else the tools/ of the source tree this was built from, else the
/// installed share/cargodyn/tools (`make install`).
std::filesystem::path tools_dir();

}  // namespace cargodyn
