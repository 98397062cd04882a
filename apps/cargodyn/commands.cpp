// The subcommands: check, settle, run, serve, compare, report.
#include "cargo_run.hpp"
#include "cargodyn/setup/cargo_setup.hpp"
#include "coupled_run.hpp"
#include "commands.hpp"
#include "provenance.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/core/tools_dir.hpp"
#include "cargodyn/fmu/build_fmu.hpp"
#include "cargodyn/scenario/coupling_config.hpp"
#include "cargodyn/scenario/describe.hpp"
#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/scenario/vehicle_run.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <omp.h>

#include <cstdlib>

namespace cargodyn::app {

void use_threads(scenario::Scenario& s, const CommonOptions& options) {
    if (options.threads > 0) s.run.threads = options.threads;
    if (s.run.threads > 0) omp_set_num_threads(s.run.threads);
    s.run.threads = omp_get_max_threads();
}

scenario::Scenario load(const std::filesystem::path& file, const CommonOptions& options) {
    auto s = scenario::load_scenario(file);
    use_threads(s, options);
    return s;
}

namespace {

void require_cargo_run(const scenario::Scenario& s) {
    if (s.has_vehicle && !s.has_cargo)
        throw ScenarioError(fmt::format(
            "{}: the scenario has a vehicle but no particle cargo ([tank] + [cargo]); there is "
            "nothing to settle",
            s.file.string()));
}

/// Run `body` in a fresh run directory that starts with the scenario as it was read; on a
/// simulation failure keep the folder as .failed.
template <class Body>
void in_run_directory(const scenario::Scenario& s, const std::filesystem::path& out, Body&& body) {
    io::RunDirectory dir(out);
    write_resolved_scenario(s, dir.temporary());
    try {
        body(dir);
    } catch (const SimulationError& e) {
        const auto kept = keep_failed_run(dir, e.what());
        throw SimulationError(fmt::format("{}\n  the partial run is kept in {} (error.txt, "
                                          "settled.ckpt)",
                                          e.what(), kept.string()));
    }
    dir.commit();
}

/// The settled bed's solid fraction, when the cache (or the scenario's checkpoint) holds it.
std::string packing_line(const scenario::Scenario& s) {
    if (!s.has_cargo || s.cargo.settles_as == scenario::CargoModelKind::liquid) return "";
    std::filesystem::path source;
    const auto packing = setup::settled_packing(s, &source);
    if (!packing) return "packing   not settled yet: settling measures the solid fraction (settle.json)\n";
    if (packing->samples == 0)
        return fmt::format("packing   settled ({}), too thin a bed for an interior to measure the solid fraction in\n",
                           source.string());
    return fmt::format("packing   settled solid fraction {:.4f} (measured in {})\n", packing->solid_fraction,
                       source.string());
}

}  // namespace

std::string check_report(const scenario::Scenario& s) {
    // everything a run reads, the files the scenario names included, so that a scenario that
    // passes does not fail on its input later
    std::string warnings;
    if (s.has_cargo) {
        setup::make_tank(s);  // the mesh must be closed and oriented
        (void)setup::time_step(s);
        if (s.motion) (void)setup::make_motion(*s.motion);  // a table: read and checked row by row
        if (s.cargo.checkpoint)
            if (const auto differences = setup::check_checkpoint(s); !differences.empty())
                warnings += fmt::format("warning: [cargo] checkpoint {} was settled from other inputs ({}); "
                                        "it is used as it is\n",
                                        s.cargo.checkpoint->string(), differences);
    }
    return fmt::format("{}: ok\n{}{}\n{}", s.file.string(), warnings, scenario::describe(s), packing_line(s));
}

int check(const std::filesystem::path& file, const CommonOptions& options) {
    fmt::print("{}", check_report(load(file, options)));
    return 0;
}

void settle(const scenario::Scenario& s, const std::filesystem::path& out, const CommonOptions& options) {
    require_cargo_run(s);
    in_run_directory(s, out, [&](io::RunDirectory& dir) {
        auto settled = setup::make_settled_cargo(s, options.quiet);
        write_settled_state(s, settled, dir);
    });
    if (!options.quiet) fmt::print("settled state written to {}/settled.ckpt\n", out.string());
}

int settle(const std::filesystem::path& file, const std::filesystem::path& out,
           const CommonOptions& options) {
    settle(load(file, options), out, options);
    return 0;
}

namespace {
/// The FMU binary of `fmi_version`: in $CARGODYN_FMU_BINARY_DIR, else lib/cargodyn beside the
/// program (the build tree), else ../lib/cargodyn (an installed program).
std::filesystem::path fmu_binary(int fmi_version) {
    const std::string name = fmt::format("cargodyn_cargo_fmi{}.so", fmi_version);
    if (const char* dir = std::getenv("CARGODYN_FMU_BINARY_DIR")) return std::filesystem::path(dir) / name;
    std::error_code ec;
    const auto exe_dir = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
    for (const auto& dir : {exe_dir / "lib" / "cargodyn", exe_dir.parent_path() / "lib" / "cargodyn"})
        if (std::filesystem::is_regular_file(dir / name)) return dir / name;
    return exe_dir / "lib" / "cargodyn" / name;
}
}  // namespace

int fmu(const std::filesystem::path& file, const std::filesystem::path& out, int fmi_version, bool portable,
        const CommonOptions& options) {
    const auto s = load(file, options);
    fmu::FmuBuildOptions o;
    o.fmi_version = fmi_version;
    o.output = out;
    o.binary = fmu_binary(fmi_version);
    o.generation_tool = version_line();
    o.bundle_libraries = portable;
    o.quiet = options.quiet;
    const auto report = fmu::build_fmu(s, o);
    if (!options.quiet)
        fmt::print("{}: FMI {}.0 co-simulation FMU of the {} cargo ({} particles, {:.1f} kg), exchange interval {} s, "
                   "instantiation token {}\n",
                   out.string(), fmi_version, report.cargo_kind, report.particles, report.mass,
                   report.exchange_interval, report.token);
    if (!options.quiet && portable)
        fmt::print("bundled beside the binary: {}\n", fmt::join(report.bundled, ", "));
    return 0;
}

int run(const std::filesystem::path& file, const std::filesystem::path& out,
        const CommonOptions& options) {
    run(load(file, options), out, options);
    return 0;
}

void run(const scenario::Scenario& s, const std::filesystem::path& out, const CommonOptions& options) {
    if (s.has_vehicle && !s.has_cargo) {  // the truck alone, with its rigid cargo
        in_run_directory(s, out, [&](io::RunDirectory& dir) {
            scenario::run_vehicle_scenario(*s.vehicle, dir.temporary(), options.quiet, provenance_json(s));
        });
        if (!options.quiet) fmt::print("results in {}\n", out.string());
        return;
    }
    if (s.has_vehicle) {  // the truck with its cargo, whichever model it is
        CoupledReport coupled;
        in_run_directory(s, out, [&](io::RunDirectory& dir) { coupled = run_coupled(s, dir, options.quiet); });
        if (!options.quiet)
            fmt::print("{} exchange intervals in {:.1f} s (cargo {:.1f} s, coupling {:.2f} s); results in {}\n",
                       coupled.intervals, coupled.wall_seconds, coupled.cargo_seconds,
                       coupled.coupling_seconds, out.string());
        return;
    }
    if (!s.motion)
        throw ScenarioError(fmt::format("{}: nothing to run: the scenario has neither [motion] nor [vehicle] "
                                        "(a cargo for `cargodyn serve` or `cargodyn fmu`)",
                                        s.file.string()));
    RunReport report;
    in_run_directory(s, out, [&](io::RunDirectory& dir) {
        auto settled = setup::make_settled_cargo(s, options.quiet);
        write_settled_state(s, settled, dir);
        const auto facts = settled.facts;
        const auto cargo = setup::make_cargo_model(s, std::move(settled));
        report = run_prescribed_motion(s, *cargo, facts, dir, options.quiet);
        if (s.output.figures && !draw_figures(dir.temporary(), options.quiet))
            fmt::print(stderr, "cargodyn: warning: the figures could not be drawn (see "
                               "tools/plot_cargo.py); the results are complete\n");
    });
    if (!options.quiet && report.microseconds_per_particle_step > 0.0)
        fmt::print("{} steps in {:.1f} s ({:.3f} us per particle-step); results in {}\n",
                   report.steps, report.wall_seconds, report.microseconds_per_particle_step,
                   out.string());
    else if (!options.quiet)
        fmt::print("{} steps in {:.3f} s; results in {}\n", report.steps, report.wall_seconds, out.string());
}

int report(const std::vector<std::filesystem::path>& run_dirs, const CommonOptions& options) {
    int failures = 0;
    for (const auto& d : run_dirs) {
        if (!std::filesystem::exists(d / "timeseries.csv"))
            throw IoError(fmt::format("{}: not a run directory (no timeseries.csv)", d.string()));
        if (!draw_figures(d, options.quiet)) ++failures;
    }
    return failures == 0 ? 0 : 1;
}

}  // namespace cargodyn::app

namespace cargodyn::app {

int serve(const std::filesystem::path& file, const ServeOptions& serve, const CommonOptions& options) {
    const auto s = load(file, options);
    require_cargo_run(s);
    ServeOptions o = serve;
    o.quiet = options.quiet;
    serve_cargo(s, o);
    return 0;
}

int compare(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out,
            const CommonOptions& options) {
    for (const auto& d : run_dirs)
        for (const char* name : {"timeseries.csv", "summary.json"})
            if (!std::filesystem::exists(d / name))
                throw IoError(fmt::format("{}: not a finished vehicle run directory (no {})", d.string(), name));
    io::RunDirectory dir(out);
    std::string command = fmt::format("/usr/bin/python3 '{}/compare_runs.py' '{}'", tools_dir().string(),
                                      dir.temporary().string());
    for (const auto& d : run_dirs) command += fmt::format(" '{}'", d.string());
    if (options.quiet) command += " >/dev/null";
    if (std::system(command.c_str()) != 0)
        throw IoError(fmt::format("{}: tools/compare_runs.py failed on these runs (see its message above); "
                                  "nothing was written",
                                  out.string()));
    dir.commit();
    if (!options.quiet) fmt::print("comparison in {} (figures, summary.md, summary.csv)\n", out.string());
    return 0;
}

}  // namespace cargodyn::app
