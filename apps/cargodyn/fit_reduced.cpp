// cargodyn fit-reduced RUN_DIR... -o FILE: a reduced cargo model fitted to particle runs
// (setup/reduced_fit.hpp), written as the fitted-model file [cargo.reduced] parameters names,
// with the fit's residuals and, for a liquid, the fitted modes against the theory's in its head.
#include "commands.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/io/run_directory.hpp"
#include "cargodyn/scenario/reduced_tables.hpp"
#include "cargodyn/setup/reduced_fit.hpp"

#include <fmt/core.h>

#include <numbers>

namespace cargodyn::app {

namespace {

std::string runs_comment(const std::vector<std::filesystem::path>& dirs) {
    std::string s;
    for (const auto& d : dirs) s += fmt::format("#   {}\n", d.string());
    return s;
}

/// The liquid fit's head: per direction and mode, fitted against theory.
std::string liquid_comment(const setup::LiquidFit& fit, int modes) {
    std::string s = fmt::format("# A reduced liquid cargo fitted by cargodyn fit-reduced ({} modes per direction)\n"
                                "# from the particle runs below; docs/models/reduced_cargo.md.\n",
                                modes);
    for (const auto& d : fit.directions) {
        s += fmt::format("# {}: force residual {:.3f}, moment residual {:.3f}, from\n{}", d.direction,
                         d.force_residual, d.moment_residual, runs_comment(d.runs));
        if (!d.note.empty()) s += "#   " + d.note + "fitted with fewer\n";
        for (std::size_t n = 0; n < d.fitted.size(); ++n) {
            const auto& f = d.fitted[n];
            s += fmt::format("#   mode {}: {:.4f} Hz, {:.0f} kg, height {:.3f} m, damping {:.4f}", n + 1,
                             f.frequency / (2.0 * std::numbers::pi), f.mass, f.height, f.damping_ratio);
            if (n < d.theory.size()) {
                const auto& t = d.theory[n];
                s += fmt::format("; theory{} {:.4f} Hz, {:.0f} kg, {:.3f} m (ratios {:.4f}, {:.4f})",
                                 d.theory_note.empty() ? "" : " (" + d.theory_note + ")",
                                 t.frequency / (2.0 * std::numbers::pi), t.mass, t.height, f.frequency / t.frequency,
                                 f.mass / t.mass);
            }
            s += "\n";
        }
    }
    for (const auto& [dir, axis] : fit.inertia_runs)
        s += fmt::format("# {} inertia: {:.3f} of the frozen liquid's, from\n#   {}\n",
                         axis == 0 ? "roll" : axis == 1 ? "pitch" : "yaw", fit.inertia_factors[axis], dir.string());
    return s + "# The whole tank's modes, shared out by the compartments' masses.\n";
}

io::JsonValue mode_json(const cargo::SloshMode& m, bool fitted) {
    io::JsonValue o = io::JsonValue::object();
    o["frequency_hz"] = m.frequency / (2.0 * std::numbers::pi);
    o["mass_kg"] = m.mass;
    o["height_m"] = m.height;
    if (fitted) o["damping_ratio"] = m.damping_ratio;
    return o;
}

/// The liquid fit's head as JSON: per direction the fitted modes, the theory's and the ratios.
io::JsonValue liquid_report(const setup::LiquidFit& fit) {
    io::JsonValue report = io::JsonValue::object();
    io::JsonValue& directions = report["directions"];
    directions = io::JsonValue::array();
    for (const auto& d : fit.directions) {
        io::JsonValue o = io::JsonValue::object();
        o["direction"] = d.direction;
        o["force_residual"] = d.force_residual;
        o["moment_residual"] = d.moment_residual;
        o["theory_note"] = d.theory_note;
        io::JsonValue& modes = o["modes"];
        modes = io::JsonValue::array();
        for (std::size_t n = 0; n < d.fitted.size(); ++n) {
            io::JsonValue m = io::JsonValue::object();
            m["fitted"] = mode_json(d.fitted[n], true);
            if (n < d.theory.size()) {
                m["theory"] = mode_json(d.theory[n], false);
                m["frequency_ratio"] = d.fitted[n].frequency / d.theory[n].frequency;
                m["mass_ratio"] = d.fitted[n].mass / d.theory[n].mass;
            }
            modes.push_back(std::move(m));
        }
        io::JsonValue& runs = o["runs"];
        runs = io::JsonValue::array();
        for (const auto& r : d.runs) runs.push_back(r.string());
        directions.push_back(std::move(o));
    }
    return report;
}

}  // namespace

int fit_reduced(const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out, int modes,
                const std::filesystem::path& report, const CommonOptions& options) {
    std::vector<setup::FitRun> runs;
    for (const auto& d : run_dirs) runs.push_back(setup::read_fit_run(d));
    const bool liquid = runs.front().scenario.cargo.settles_as == scenario::CargoModelKind::liquid;
    if (!liquid && !report.empty())
        throw ScenarioError(fmt::format("fit-reduced --report {}: a report is written for a liquid fit only; "
                                        "{} carries granulate", report.string(), run_dirs.front().string()));
    std::string text;
    if (liquid) {
        const setup::LiquidFit fit = setup::fit_liquid(runs, modes);
        text = scenario::fitted_file_text(liquid_comment(fit, modes), fit.compartments, fit.inertia_factors);
        if (!report.empty()) io::write_json_file(report, liquid_report(fit));
    } else {
        const setup::GranularFit fit = setup::fit_granular(runs);
        const std::string comment = fmt::format(
            "# A reduced granular cargo fitted by cargodyn fit-reduced from the particle runs below\n"
            "# (docs/models/reduced_cargo.md): wrench residual {:.4f} of the weight with the defaults,\n"
            "# {:.4f} fitted ({} evaluations).\n{}",
            fit.residual_before, fit.residual_after, fit.evaluations, runs_comment(run_dirs));
        text = scenario::fitted_file_text(comment, fit.parameters);
    }
    io::write_file_atomically(out, [&](std::ostream& file) { file << text; });
    if (!options.quiet) fmt::print("{}fitted model in {}\n", text, out.string());
    return 0;
}

}  // namespace cargodyn::app
