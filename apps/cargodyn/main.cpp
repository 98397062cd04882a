// cargodyn command-line program: check, settle, run, serve, fmu, compare, report, fit-reduced, study.
#include "commands.hpp"
#include "provenance.hpp"
#include "coupled_run.hpp"

#include "cargodyn/core/error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    using namespace cargodyn;
    CLI::App cli{"cargodyn: sloshing granular and liquid cargo in transport vehicles"};
    cli.require_subcommand(1);
    cli.set_version_flag("--version", app::version_line());
    app::CommonOptions common;
    cli.add_flag("-q,--quiet", common.quiet, "no progress output");
    cli.add_option("-j,--threads", common.threads, "OpenMP threads (overrides [run] threads)");

    std::filesystem::path scenario, out;
    std::vector<std::filesystem::path> run_dirs;

    auto* check = cli.add_subcommand("check", "validate a scenario file without running it");
    check->add_option("scenario", scenario, "scenario TOML file")->required();

    auto* settle = cli.add_subcommand("settle", "fill and settle the cargo, save a checkpoint");
    settle->add_option("scenario", scenario, "scenario TOML file")->required();
    settle->add_option("-o,--output", out, "run directory to create")->required();

    auto* run = cli.add_subcommand("run", "settle (or load a checkpoint) and run the scenario");
    run->add_option("scenario", scenario, "scenario TOML file")->required();
    run->add_option("-o,--output", out, "run directory to create")->required();

    app::ServeOptions serve_options;
    auto* serve = cli.add_subcommand("serve", "serve the scenario's settled cargo over TCP (docs/cosim-protocol.md)");
    serve->add_option("scenario", scenario, "scenario TOML file")->required();
    serve->add_option("-p,--port", serve_options.port, "TCP port (0: any free port, printed)")->check(CLI::Range(0, 65535));
    serve->add_option("--address", serve_options.address, "bind address; other than loopback only with a token");
    serve->add_option("--token", serve_options.token, "shared token the client must give (else [coupling] token)");
    serve->add_option("--max-sessions", serve_options.max_sessions, "exit after this many sessions (0: until a signal)");
    serve->add_flag("--accept-client-interval", serve_options.accept_client_interval,
                    "accept any exchange interval the client names instead of insisting on [coupling] "
                    "exchange_interval (docs/cosim-protocol.md, section 4)");

    int fmi_version = 3;
    auto* fmu = cli.add_subcommand("fmu", "write the scenario's settled cargo as a co-simulation FMU (docs/fmu.md)");
    fmu->add_option("scenario", scenario, "scenario TOML file")->required();
    fmu->add_option("-o,--output", out, "the .fmu file to write")->required();
    fmu->add_option("--fmi", fmi_version, "FMI version: 3 (default) or 2")->check(CLI::IsMember({2, 3}));
    bool portable = false;
    fmu->add_flag("--portable", portable,
                  "bundle the shared libraries the binary needs (all but glibc's) beside it");

    auto* compare = cli.add_subcommand("compare", "overlay finished vehicle runs in figures and tabulate them");
    compare->add_option("run_dirs", run_dirs, "run directories")->required();
    compare->add_option("-o,--output", out, "folder to create for the figures and tables")->required();

    auto* report = cli.add_subcommand("report", "draw the figures of finished runs");
    report->add_option("run_dirs", run_dirs, "run directories")->required();

    int modes = 2;
    std::filesystem::path fit_report;
    auto* fit = cli.add_subcommand("fit-reduced", "fit a reduced cargo model to particle runs (docs/models/reduced_cargo.md)");
    fit->add_option("run_dirs", run_dirs, "prescribed-motion runs of one cargo (scenarios/fit/)")->required();
    fit->add_option("-o,--output", out, "the fitted-model file to write (TOML)")->required();
    fit->add_option("--modes", modes, "liquid: modes per direction (default 2)")->check(CLI::Range(1, 5));
    fit->add_option("--report", fit_report, "liquid: also write the fitted modes against theory as JSON");

    app::StudyOptions study_options;
    auto* study = cli.add_subcommand("study", "run a study: a scenario's keys varied over many runs, on a local pool "
                                              "or a Dask cluster (docs/studies.md)");
    study->add_option("study", study_options.study, "study TOML file")->required();
    study->add_option("-o,--output", study_options.out, "the study's folder (created, or resumed)")->required();
    study->add_option("--workers", study_options.workers, "local pool size (default: the CPU count)")
        ->check(CLI::Range(1, 4096));
    study->add_option("--scheduler", study_options.scheduler, "a Dask scheduler, tcp://HOST:8786, instead of the pool")
        ->excludes("--workers");
    study->add_flag("--retry-failed", study_options.retry_failed, "rerun the variants that failed before");

    for (auto* sub : {check, settle, run, serve, fmu, compare, report, fit}) {
        sub->add_flag("-q,--quiet", common.quiet, "no progress output");
        sub->add_option("-j,--threads", common.threads, "OpenMP threads");
    }

    study->add_flag("-q,--quiet", common.quiet, "no progress output");

    CLI11_PARSE(cli, argc, argv);
    try {
        if (*check) return app::check(scenario, common);
        if (*settle) return app::settle(scenario, out, common);
        if (*run) return app::run(scenario, out, common);
        if (*serve) return app::serve(scenario, serve_options, common);
        if (*fmu) return app::fmu(scenario, out, fmi_version, portable, common);
        if (*compare) return app::compare(run_dirs, out, common);
        if (*report) return app::report(run_dirs, common);
        if (*fit) return app::fit_reduced(run_dirs, out, modes, fit_report, common);
        if (*study) return app::study(study_options, common);
    } catch (const Error& e) {
        fmt::print(stderr, "cargodyn: error: {}\n", e.what());
        return e.exit_code();
    } catch (const std::exception& e) {
        fmt::print(stderr, "cargodyn: internal error: {}\n", e.what());
        return 70;
    }
    return 0;
}
