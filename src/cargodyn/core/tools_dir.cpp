#include "cargodyn/core/tools_dir.hpp"

#include <cstdlib>

namespace cargodyn {

std::filesystem::path tools_dir() {
    if (const char* dir = std::getenv("CARGODYN_TOOLS_DIR"); dir && *dir) return dir;
    std::error_code ec;
    if (std::filesystem::is_directory(CARGODYN_SOURCE_TOOLS_DIR, ec)) return CARGODYN_SOURCE_TOOLS_DIR;
    return CARGODYN_INSTALLED_TOOLS_DIR;
}

}  // namespace cargodyn
