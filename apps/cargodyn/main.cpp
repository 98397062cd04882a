// cargodyn command-line program: check, settle, run, report.
#include "commands.hpp"

#include "cargodyn/core/error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    using namespace cargodyn;
    CLI::App cli{"cargodyn: sloshing granular and liquid cargo in transport vehicles"};
    cli.require_subcommand(1);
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

    auto* report = cli.add_subcommand("report", "draw the figures of finished runs");
    report->add_option("run_dirs", run_dirs, "run directories")->required();

    for (auto* sub : {check, settle, run, report}) {
        sub->add_flag("-q,--quiet", common.quiet, "no progress output");
        sub->add_option("-j,--threads", common.threads, "OpenMP threads");
    }

    CLI11_PARSE(cli, argc, argv);
    try {
        if (*check) return app::check(scenario, common);
        if (*settle) return app::settle(scenario, out, common);
        if (*run) return app::run(scenario, out, common);
        if (*report) return app::report(run_dirs, common);
    } catch (const Error& e) {
        fmt::print(stderr, "cargodyn: error: {}\n", e.what());
        return e.exit_code();
    } catch (const std::exception& e) {
        fmt::print(stderr, "cargodyn: internal error: {}\n", e.what());
        return 70;
    }
    return 0;
}
