#include "cargodyn/setup/reduced_fit.hpp"

#include "cargodyn/cargo/modal_fit.hpp"
#include "cargodyn/cargo/reduced_granular_model.hpp"
#include "cargodyn/cargo/rigid_cargo_model.hpp"
#include "cargodyn/cargo/sloshing_theory.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/setup/cargo_setup.hpp"
#include "cargodyn/setup/reduced_setup.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <sstream>

namespace cargodyn::setup {

namespace {

/// The columns of a CSV file with a "name [unit]" header, by name.
std::map<std::string, std::vector<double>> read_csv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw IoError(fmt::format("{}: cannot be read", file.string()));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string cell; std::getline(header, cell, ',');) {
        const auto bracket = cell.find(" [");
        names.push_back(bracket == std::string::npos ? cell : cell.substr(0, bracket));
    }
    std::map<std::string, std::vector<double>> columns;
    for (int row = 2; std::getline(in, line); ++row) {
        std::stringstream cells(line);
        std::size_t k = 0;
        for (std::string cell; std::getline(cells, cell, ','); ++k) {
            if (k >= names.size()) throw IoError(fmt::format("{}:{}: more cells than the header has", file.string(), row));
            try {
                columns[names[k]].push_back(std::stod(cell));
            } catch (const std::exception&) {
                throw IoError(fmt::format("{}:{}: cell {} is not a number: '{}'", file.string(), row, k + 1, cell));
            }
        }
    }
    return columns;
}

const std::vector<double>& column(const std::map<std::string, std::vector<double>>& table,
                                  const std::string& name, const std::filesystem::path& file) {
    const auto it = table.find(name);
    if (it == table.end()) throw IoError(fmt::format("{}: no column '{}'", file.string(), name));
    return it->second;
}

/// The settled cargo every run of a fit shares (their fingerprints must agree).
SettledCargo shared_settled_cargo(const std::vector<FitRun>& runs) {
    if (runs.empty()) throw ScenarioError("fit-reduced: no runs given");
    const std::string key = fingerprint(runs.front().scenario);
    for (const FitRun& r : runs)
        if (fingerprint(r.scenario) != key)
            throw ScenarioError(fmt::format("fit-reduced: {} has another tank or cargo than {}; a fit "
                                            "takes the runs of one settled cargo",
                                            r.dir.string(), runs.front().dir.string()));
    scenario::Scenario s = runs.front().scenario;
    const auto checkpoint = runs.front().dir / "settled.ckpt";
    if (std::filesystem::is_regular_file(checkpoint)) s.cargo.checkpoint = checkpoint;
    return make_settled_cargo(s, true);
}

/// The scenario of a run as a reduced cargo of the theory's `modes` (no fitted file).
scenario::Scenario as_reduced(scenario::Scenario s, int modes) {
    s.cargo.model = scenario::CargoModelKind::reduced;
    s.cargo.reduced = scenario::ReducedConfig{};
    s.cargo.reduced.modes = modes;
    return s;
}

/// A run that turns the tank (roll_sine, or a table with angles) rather than accelerating it.
bool is_rotation_run(const FitRun& run) {
    const auto kind = run.scenario.motion->kind;
    return kind == scenario::MotionKind::roll_sine || kind == scenario::MotionKind::table;
}

/// The unit axis the run's prescribed acceleration points along (x or y).
int excited_axis(const FitRun& run) {
    const auto& m = *run.scenario.motion;
    if (m.kind != scenario::MotionKind::constant_acceleration)
        throw ScenarioError(fmt::format("fit-reduced: {} is not a constant_acceleration run (the fit's "
                                        "runs accelerate the tank along x or y: scenarios/fit/)",
                                        run.dir.string()));
    const double ax = std::abs(m.acceleration[0]), ay = std::abs(m.acceleration[1]);
    if (std::max(ax, ay) <= 10.0 * std::abs(m.acceleration[2]) || std::min(ax, ay) > 1e-3 * std::max(ax, ay))
        throw ScenarioError(fmt::format("fit-reduced: {} accelerates the tank along [{}, {}, {}] m/s^2; "
                                        "expected along x or along y alone",
                                        run.dir.string(), m.acceleration[0], m.acceleration[1], m.acceleration[2]));
    return ax > ay ? 0 : 1;
}

/// One liquid run as the modal fit's record: the sloshing parts of force and moment.
cargo::ModalRecord modal_record(const FitRun& run, const cargo::CargoProperties& twin_properties,
                                const geometry::TriangleMesh& tank, int axis) {
    const auto motion_model = make_motion(*run.scenario.motion);
    const cargo::MotionFunction motion = [&](double t) { return motion_model->at(t); };
    cargo::RigidCargoModel twin(twin_properties, tank);
    cargo::ModalRecord record;
    record.dt = run.time[1] - run.time[0];
    const Vec3& c = twin_properties.centre_of_gravity;
    for (std::size_t k = 0; k < run.time.size(); ++k) {
        // a sample is the mean over the span before it: the record's time is the span's middle
        const cargo::CargoWrench rigid = twin.advance_to(run.time[k], motion);
        const TankMotion m = motion(run.time[k] - 0.5 * record.dt);
        const Vec3 a = m.rotation_tank_to_world.transpose() * m.acceleration;
        const Vec3 force = run.force[k] - rigid.tank.force;
        const Vec3 moment = run.torque[k] - rigid.tank.torque - c.cross(force);
        record.acceleration.push_back(a[axis]);
        record.force.push_back(force[axis]);
        record.moment.push_back(axis == 0 ? moment.y() : -moment.x());
    }
    return record;
}

std::vector<cargo::SloshMode> as_modes(const std::vector<cargo::FittedMode>& fitted) {
    std::vector<cargo::SloshMode> out;
    for (const auto& f : fitted) out.push_back({f.frequency, f.mass, f.height, f.damping_ratio});
    return out;
}

/// Nelder-Mead on f over R^n from x0 with initial steps `step` (Lagarias et al. 1998's
/// coefficients); at most `budget` evaluations. Returns the best point; `evaluations` is set.
std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                                std::vector<double> x0, double step, int budget, int& evaluations) {
    const std::size_t n = x0.size();
    std::vector<std::vector<double>> p(n + 1, x0);
    std::vector<double> v(n + 1);
    for (std::size_t i = 0; i < n; ++i) p[i + 1][i] += step;
    evaluations = 0;
    for (std::size_t i = 0; i <= n; ++i) v[i] = f(p[i]), ++evaluations;
    auto along = [&](const std::vector<double>& centre, const std::vector<double>& worst, double t) {
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = centre[i] + t * (worst[i] - centre[i]);
        return x;
    };
    while (evaluations < budget) {
        std::vector<std::size_t> order(n + 1);
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](auto a, auto b) { return v[a] < v[b]; });
        std::vector<std::vector<double>> ps;
        std::vector<double> vs;
        for (auto i : order) ps.push_back(p[i]), vs.push_back(v[i]);
        p = ps, v = vs;
        if (v[n] - v[0] <= 1e-10 * (std::abs(v[0]) + 1e-30)) break;
        std::vector<double> centre(n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) centre[j] += p[i][j] / n;
        const auto reflected = along(centre, p[n], -1.0);
        const double fr = f(reflected);
        ++evaluations;
        if (fr < v[0]) {
            const auto expanded = along(centre, p[n], -2.0);
            const double fe = f(expanded);
            ++evaluations;
            if (fe < fr) p[n] = expanded, v[n] = fe;
            else p[n] = reflected, v[n] = fr;
        } else if (fr < v[n - 1]) {
            p[n] = reflected, v[n] = fr;
        } else {
            const bool outside = fr < v[n];
            const auto contracted = along(centre, p[n], outside ? -0.5 : 0.5);
            const double fc = f(contracted);
            ++evaluations;
            if (fc < std::min(fr, v[n])) {
                p[n] = contracted, v[n] = fc;
            } else {
                for (std::size_t i = 1; i <= n; ++i) {
                    p[i] = along(p[0], p[i], 0.5);
                    v[i] = f(p[i]);
                    ++evaluations;
                }
            }
        }
    }
    return p[std::min_element(v.begin(), v.end()) - v.begin()];
}

// The bed's parameters in an unbounded space: logarithms of the positive ones, the logit of
// the bounded ones, so that Nelder-Mead cannot leave their ranges. The stop's frequency is kept
// within 2-50 Hz: a bed on a wall is not softer than the truck's pitch mode (a softer stop made
// the fitted bed bounce the truck), and a stiffer stop would shorten the sub-step.
double logit(double x) { return std::log(x / (1.0 - x)); }
double logistic(double y) { return 1.0 / (1.0 + std::exp(-y)); }

std::vector<double> encode(const cargo::HeapParameters& h) {
    return {std::log(h.friction),
            std::log(h.clearance_along + 1e-3),
            std::log(h.clearance_across + 1e-3),
            logit(std::clamp((h.stop_frequency_hz - 2.0) / 48.0, 0.01, 0.99)),
            logit(std::clamp(h.restitution / 0.5, 0.01, 0.99)),
            logit(std::clamp(h.repose_angle_along_deg / 80.0, 0.01, 0.99)),
            logit(std::clamp(h.repose_angle_across_deg / 80.0, 0.01, 0.99)),
            logit(std::clamp(h.flowing_fraction, 0.01, 0.99))};
}

cargo::HeapParameters decode(const std::vector<double>& x) {
    cargo::HeapParameters h;
    h.friction = std::exp(x[0]);
    h.clearance_along = std::max(0.0, std::exp(x[1]) - 1e-3);
    h.clearance_across = std::max(0.0, std::exp(x[2]) - 1e-3);
    h.stop_frequency_hz = 2.0 + 48.0 * logistic(x[3]);  // 2 ... 50 Hz
    h.restitution = 0.5 * logistic(x[4]);  // a bed on a wall dissipates: at most its grains' 0.5
    h.repose_angle_along_deg = 80.0 * logistic(x[5]);
    h.repose_angle_across_deg = 80.0 * logistic(x[6]);
    h.flowing_fraction = logistic(x[7]);
    return h;
}

void fit_inertia(const std::vector<FitRun>& runs, const SettledCargo& settled,
                 const std::vector<CompartmentShare>& shares, LiquidFit& fit) {
    // the fitted modes on the frozen twin, run under each turning motion: about the axis it
    // turns most, the moment they leave is the inertia the frozen twin has too many, -dI alpha
    // (least squares over the runs of that axis)
    const cargo::CargoProperties frozen = settled.model->properties();
    std::vector<cargo::SloshCompartment> compartments;
    for (std::size_t k = 0; k < shares.size(); ++k) {
        cargo::SloshCompartment c;
        c.centre = shares[k].centre, c.mass = shares[k].mass;
        c.along = fit.compartments[k].along, c.across = fit.compartments[k].across;
        compartments.push_back(std::move(c));
    }
    Vec3 moment_alpha = Vec3::Zero(), alpha_alpha = Vec3::Zero();
    for (const FitRun& run : runs) {
        if (!is_rotation_run(run)) continue;
        const auto motion_model = make_motion(*run.scenario.motion);
        const cargo::MotionFunction motion = [&](double t) { return motion_model->at(t); };
        cargo::ReducedLiquidModel model(frozen, compartments, *settled.model->tank());
        Vec3 run_moment = Vec3::Zero(), run_alpha = Vec3::Zero();
        for (std::size_t k = 0; k < run.time.size(); ++k) {
            const cargo::CargoWrench w = model.advance_to(run.time[k], motion);
            const double span = k > 0 ? run.time[k] - run.time[k - 1] : run.time[0];
            const TankMotion m = motion(run.time[k] - 0.5 * span);
            const Vec3 alpha = m.rotation_tank_to_world.transpose() * m.angular_acceleration;
            run_moment += (run.torque[k] - w.tank.torque).cwiseProduct(-alpha);
            run_alpha += alpha.cwiseProduct(alpha);
        }
        int axis = 0;
        run_alpha.maxCoeff(&axis);
        moment_alpha[axis] += run_moment[axis];
        alpha_alpha[axis] += run_alpha[axis];
        fit.inertia_runs.push_back({run.dir, axis});
    }
    for (int axis = 0; axis < 3; ++axis)
        if (alpha_alpha[axis] > 0.0)
            fit.inertia_factors[axis] = std::clamp(
                (frozen.inertia(axis, axis) + moment_alpha[axis] / alpha_alpha[axis]) / frozen.inertia(axis, axis), 0.0, 1.0);
}

}  // namespace

FitRun read_fit_run(const std::filesystem::path& dir) {
    FitRun run;
    run.dir = dir;
    const auto resolved = dir / "scenario.resolved.toml";
    if (!std::filesystem::is_regular_file(resolved))
        throw IoError(fmt::format("{}: not a finished run folder (no scenario.resolved.toml)", dir.string()));
    run.scenario = scenario::load_scenario(resolved);
    const auto model = run.scenario.cargo.model;
    if (!run.scenario.motion || run.scenario.has_vehicle ||
        (model != scenario::CargoModelKind::granular && model != scenario::CargoModelKind::liquid))
        throw ScenarioError(fmt::format("fit-reduced: {} is not a prescribed-motion run of a granular or "
                                        "liquid cargo",
                                        dir.string()));
    const auto file = dir / "timeseries.csv";
    const auto table = read_csv(file);
    run.time = column(table, "time", file);
    const char* axes[3] = {"x", "y", "z"};
    std::vector<const std::vector<double>*> f, t;
    for (const char* a : axes) {
        f.push_back(&column(table, fmt::format("force_tank_{}", a), file));
        t.push_back(&column(table, fmt::format("torque_tank_{}", a), file));
    }
    for (std::size_t k = 0; k < run.time.size(); ++k) {
        run.force.emplace_back((*f[0])[k], (*f[1])[k], (*f[2])[k]);
        run.torque.emplace_back((*t[0])[k], (*t[1])[k], (*t[2])[k]);
    }
    if (run.time.size() < 100)
        throw IoError(fmt::format("{}: {} samples; a fit needs a run of at least 100", file.string(), run.time.size()));
    return run;
}

LiquidFit fit_liquid(const std::vector<FitRun>& runs, int modes) {
    const SettledCargo settled = shared_settled_cargo(runs);
    const cargo::CargoProperties twin = settled.model->properties();
    const auto shares = compartment_shares(*settled.model);
    // the theory starts the search (beyond the cylinder's table, extrapolated for that alone)
    const auto theory = slosh_compartments(as_reduced(runs.front().scenario, modes), *settled.model, true);
    bool extrapolated = false;
    try {
        slosh_compartments(as_reduced(runs.front().scenario, modes), *settled.model);
    } catch (const ScenarioError&) {
        extrapolated = true;
    }
    LiquidFit out;
    for (int axis : {0, 1}) {
        std::vector<cargo::ModalRecord> records;
        FittedDirection d;
        d.direction = axis == 0 ? "along" : "across";
        for (const FitRun& run : runs)
            if (!is_rotation_run(run) && excited_axis(run) == axis) {
                records.push_back(modal_record(run, twin, *settled.model->tank(), axis));
                d.runs.push_back(run.dir);
            }
        if (records.empty()) continue;
        // the theory's modes of one compartment, their masses as the whole tank's
        d.theory = axis == 0 ? theory.front().along : theory.front().across;
        for (auto& m : d.theory) m.mass *= twin.mass / theory.front().mass;
        if (runs.front().scenario.tank.shape == scenario::TankShape::stl)
            d.theory_note = "the box of its bounds, no theory";
        else if (extrapolated && axis == 1)
            d.theory_note = "extrapolated beyond the Ritz table";
        else if (runs.front().scenario.tank.shape == scenario::TankShape::cylinder && axis == 0)
            d.theory_note = "the equivalent-depth rectangle, an approximation";
        std::vector<double> initial;
        for (const auto& m : d.theory) initial.push_back(m.frequency);
        // a mode the runs do not excite (a negative or indistinct mass) leaves the fit with one
        // mode fewer, down to one; the file's head says so
        cargo::ModalFit fit;
        for (;;) {
            try {
                fit = cargo::fit_modes(records, initial);
                break;
            } catch (const SimulationError& e) {
                if (initial.size() == 1) throw;
                d.note += fmt::format("{} modes did not fit ({}); ", initial.size(), e.what());
                initial.pop_back();
                d.theory.pop_back();
            }
        }
        d.fitted = as_modes(fit.modes);
        d.force_residual = fit.force_residual;
        d.moment_residual = fit.moment_residual;
        out.directions.push_back(std::move(d));
    }
    if (out.directions.empty()) throw ScenarioError("fit-reduced: none of the runs accelerates the tank along x or y");
    // the compartments share the tank's modes by their mass (equal compartments: the shipped
    // tanks); each mode's height stays the one above its compartment's centre
    for (const auto& share : shares) {
        scenario::FittedCompartment c;
        for (const auto& d : out.directions) {
            auto modes_k = d.fitted;
            for (auto& m : modes_k) m.mass *= share.mass / twin.mass;
            (d.direction == "along" ? c.along : c.across) = modes_k;
        }
        out.compartments.push_back(std::move(c));
    }
    fit_inertia(runs, settled, shares, out);
    return out;
}

GranularFit fit_granular(const std::vector<FitRun>& runs) {
    const SettledCargo settled = shared_settled_cargo(runs);
    const cargo::CargoProperties twin = settled.model->properties();
    const scenario::Scenario reduced = as_reduced(runs.front().scenario, 1);
    const auto beds = heap_compartments(reduced, *settled.model);
    scenario::Scenario defaults_of = runs.front().scenario;
    defaults_of.cargo.model = scenario::CargoModelKind::reduced;
    cargo::HeapParameters start;
    start.friction = defaults_of.cargo.granular.wall_friction;
    start.restitution = defaults_of.cargo.granular.restitution;
    start.repose_angle_along_deg = start.repose_angle_across_deg =
        std::atan(defaults_of.cargo.granular.friction) * 180.0 / 3.141592653589793;
    start.clearance_along = start.clearance_across = 0.01;  // a start off the boundary of the range
    std::vector<std::unique_ptr<cargo::PrescribedMotion>> motions;
    for (const FitRun& run : runs) motions.push_back(make_motion(*run.scenario.motion));
    const double weight = twin.mass * standard_gravity;
    const auto residual = [&](const std::vector<double>& x) {
        const cargo::HeapParameters p = decode(x);
        double sum = 0.0;
        std::size_t count = 0;
        for (std::size_t r = 0; r < runs.size(); ++r) {
            cargo::ReducedGranularModel model(twin, beds, p, *settled.model->tank());
            const cargo::MotionFunction motion = [&](double t) { return motions[r]->at(t); };
            for (std::size_t k = 0; k < runs[r].time.size(); ++k) {
                const cargo::CargoWrench w = model.advance_to(runs[r].time[k], motion);
                // the moment in units of the weight times a metre: the load transfer it makes
                sum += (w.tank.force - runs[r].force[k]).squaredNorm() / (weight * weight) +
                       (w.tank.torque - runs[r].torque[k]).squaredNorm() / (weight * weight);
                ++count;
            }
        }
        return std::sqrt(sum / count);
    };
    GranularFit out;
    out.residual_before = residual(encode(start));
    // the residual has several basins (a bed held by friction, or sliding to its stop; a low or a
    // high repose): Nelder-Mead from a grid of starts, the best end kept
    std::vector<double> best;
    double best_value = 1e300;
    for (double friction : {0.3, 0.6})
        for (double repose : {15.0, 25.0})
            for (double clearance : {0.02, 0.15}) {
                cargo::HeapParameters p = start;
                p.friction = friction, p.repose_angle_along_deg = p.repose_angle_across_deg = repose;
                p.clearance_along = p.clearance_across = clearance;
                int evaluations = 0;
                const auto x = nelder_mead(residual, encode(p), 0.4, 800, evaluations);
                out.evaluations += evaluations;
                if (const double v = residual(x); v < best_value) best = x, best_value = v;
            }
    out.parameters = decode(best);
    out.residual_after = best_value;
    return out;
}

}  // namespace cargodyn::setup
