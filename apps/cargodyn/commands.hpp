// The subcommands of the cargodyn program; one file per subcommand.
#pragma once

#include "cargodyn/scenario/scenario.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cargodyn::app {

struct CommonOptions {
    bool quiet = false;
    int threads = 0;  ///< overrides [run] threads when > 0
};

/// The scenario of `file`, with the thread count of `options` applied (use_threads).
scenario::Scenario load(const std::filesystem::path& file, const CommonOptions& options);
/// Set OpenMP's thread count from `options` (else the scenario's [run] threads) and record the
/// count the run will use in `s.run.threads`.
void use_threads(scenario::Scenario& s, const CommonOptions& options);

/// What `cargodyn check` prints: every file the scenario names read and checked, then its
/// description. Throws the error of the first problem found.
std::string check_report(const scenario::Scenario& s);

int check(const std::filesystem::path& scenario, const CommonOptions& options);
int settle(const std::filesystem::path& scenario, const std::filesystem::path& out,
           const CommonOptions& options);
int run(const std::filesystem::path& scenario, const std::filesystem::path& out,
        const CommonOptions& options);
/// The same for a scenario already loaded (the Python module's, a study's variant); its threads
/// as use_threads left them.
void settle(const scenario::Scenario& s, const std::filesystem::path& out, const CommonOptions& options);
void run(const scenario::Scenario& s, const std::filesystem::path& out, const CommonOptions& options);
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
/// liquid) written to `out` (docs/models/reduced_cargo.md); for a liquid, `report` (if not
/// empty) receives the fitted modes against the theory's as JSON (the sloshing studies read it).
int fit_reduced(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out, int modes,
                const std::filesystem::path& report, const CommonOptions& options);

/// `cargodyn study`: what to run and where (python/cargodyn/study.py, docs/studies.md).
struct StudyOptions {
    std::filesystem::path study;  ///< the study file
    std::filesystem::path out;    ///< its folder, created or resumed
    int workers = 0;              ///< local pool size; 0: the CPU count
    std::string scheduler;        ///< a Dask scheduler (tcp://HOST:8786) instead of the pool
    bool retry_failed = false;
};
/// Replaces the process with the Python package's study runner; returns only by throwing.
int study(const StudyOptions& study, const CommonOptions& options);

}  // namespace cargodyn::app
