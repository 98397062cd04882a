// The subcommands of the cargodyn program; one file per subcommand.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cargodyn::app {

struct CommonOptions {
    bool quiet = false;
    int threads = 0;  ///< overrides [run] threads when > 0
};

int check(const std::filesystem::path& scenario, const CommonOptions& options);
int settle(const std::filesystem::path& scenario, const std::filesystem::path& out,
           const CommonOptions& options);
int run(const std::filesystem::path& scenario, const std::filesystem::path& out,
        const CommonOptions& options);
struct ServeOptions;
int serve(const std::filesystem::path& scenario, const ServeOptions& serve, const CommonOptions& options);
/// `cargodyn fmu`: the scenario's cargo as a co-simulation FMU (FMI `fmi_version`, 3 or 2),
/// with the shared libraries its binary needs when `portable`.
int fmu(const std::filesystem::path& scenario, const std::filesystem::path& out, int fmi_version, bool portable,
        const CommonOptions& options);
int compare(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out,
            const CommonOptions& options);
int report(const std::vector<std::filesystem::path>& run_dirs, const CommonOptions& options);
/// `cargodyn fit-reduced`: a reduced model of the runs' cargo (`modes` per direction for a
/// liquid) written to `out` (docs/models/reduced_cargo.md).
int fit_reduced(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out, int modes,
                const CommonOptions& options);

}  // namespace cargodyn::app
