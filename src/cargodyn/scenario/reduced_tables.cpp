#include "cargodyn/scenario/reduced_tables.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

namespace cargodyn::scenario {

namespace {

constexpr double degree = std::numbers::pi / 180.0;
constexpr double two_pi = 2.0 * std::numbers::pi;

const std::vector<std::string> liquid_keys = {"modes", "damping_ratio", "roll_inertia_factor",
                                              "pitch_inertia_factor", "yaw_inertia_factor"};

/// The three inertia factors present in `r`, over the values `config` has.
void read_inertia_factors(TableReader& r, ReducedConfig& config) {
    for (auto [key, value] : {std::pair{"roll_inertia_factor", &config.roll_inertia_factor},
                              std::pair{"pitch_inertia_factor", &config.pitch_inertia_factor},
                              std::pair{"yaw_inertia_factor", &config.yaw_inertia_factor}})
        *value = r.number(key, *value, Range::closed(0.0, 1.0));
}
const std::vector<std::string> granular_keys = {"friction",           "clearance_along",
                                                "clearance_across",   "stop_frequency_hz",
                                                "restitution",        "repose_angle_along_deg",
                                                "repose_angle_across_deg", "flowing_fraction"};

/// The granular parameters present in `r`, over the values `heap` has.
void read_heap(TableReader& r, cargo::HeapParameters& heap) {
    heap.friction = r.number("friction", heap.friction, Range::non_negative());
    heap.clearance_along = r.number("clearance_along", heap.clearance_along, Range::non_negative("m"));
    heap.clearance_across = r.number("clearance_across", heap.clearance_across, Range::non_negative("m"));
    heap.stop_frequency_hz = r.number("stop_frequency_hz", heap.stop_frequency_hz, Range::positive("Hz"));
    heap.restitution = r.number("restitution", heap.restitution, Range::closed(0.0, 1.0));
    const Range angle{0.0, 90.0, false, true, "deg"};
    heap.repose_angle_along_deg = r.number("repose_angle_along_deg", heap.repose_angle_along_deg, angle);
    heap.repose_angle_across_deg = r.number("repose_angle_across_deg", heap.repose_angle_across_deg, angle);
    heap.flowing_fraction = r.number("flowing_fraction", heap.flowing_fraction, Range::closed(0.0, 1.0));
}

/// Reject the other cargo's keys, naming what this one takes.
void reject_keys(const TableReader& r, const std::vector<std::string>& keys, const char* cargo,
                 const std::vector<std::string>& valid) {
    for (const auto& key : keys)
        if (r.has(key)) {
            std::string list;
            for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
            r.fail(key, fmt::format("a key of a reduced {} cargo ({}, parameters)", cargo, list),
                   fmt::format("'{}', which belongs to the other kind of reduced cargo", key));
        }
}

cargo::SloshMode read_mode(TableReader r) {
    cargo::SloshMode m;
    m.frequency = two_pi * r.number("frequency_hz", Range::positive("Hz"));
    m.mass = r.number("mass", Range::non_negative("kg"));
    m.height = r.number("height", Range::any("m"));
    m.damping_ratio = r.number("damping_ratio", Range::closed(0.0, 1.0));
    r.finish();
    return m;
}

}  // namespace

void read_fitted_file(const std::filesystem::path& file, bool liquid, ReducedConfig& config) {
    const toml::table root = parse_toml_file(file);
    TableReader r(root, file, "");
    const std::string kind = r.keyword("kind", {"liquid", "granular"});
    if ((kind == "liquid") != liquid)
        r.fail("kind", fmt::format("\"{}\", the scenario's cargo", liquid ? "liquid" : "granular"),
               fmt::format("\"{}\"", kind));
    r.string("source", "");
    if (!liquid) {
        read_heap(r, config.heap);
        r.finish();
        return;
    }
    config.fitted.clear();
    read_inertia_factors(r, config);
    for (int k = 1; r.has(fmt::format("compartment_{}", k)); ++k) {
        TableReader c = *r.table(fmt::format("compartment_{}", k));
        FittedCompartment fitted;
        for (const char* direction : {"along", "across"}) {
            auto& modes = std::string(direction) == "along" ? fitted.along : fitted.across;
            for (int n = 1; c.has(fmt::format("{}_{}", direction, n)); ++n)
                modes.push_back(read_mode(*c.table(fmt::format("{}_{}", direction, n))));
        }
        c.finish();
        config.fitted.push_back(std::move(fitted));
    }
    r.finish();
    if (config.fitted.empty())
        throw ScenarioError(fmt::format("{}: a fitted liquid model needs at least [compartment_1] "
                                        "with [compartment_1.along_1] or [compartment_1.across_1]",
                                        file.string()));
}

ReducedConfig read_reduced(std::optional<TableReader> table, const CargoConfig& cargo) {
    ReducedConfig config;
    const bool liquid = cargo.settles_as == CargoModelKind::liquid;
    if (!liquid) {
        config.heap.friction = cargo.granular.wall_friction;
        config.heap.restitution = cargo.granular.restitution;
        config.heap.repose_angle_along_deg = config.heap.repose_angle_across_deg =
            std::atan(cargo.granular.friction) / degree;
    }
    if (!table) return config;
    TableReader& r = *table;
    if (liquid) {
        reject_keys(r, granular_keys, "liquid", liquid_keys);
        config.modes = static_cast<int>(r.integer("modes", config.modes, 1, 10));
        config.damping_ratio = r.number("damping_ratio", config.damping_ratio, Range::closed(0.0, 1.0));
        read_inertia_factors(r, config);
    } else {
        reject_keys(r, liquid_keys, "granular", granular_keys);
        read_heap(r, config.heap);
    }
    config.parameters = r.optional_path("parameters");
    if (config.parameters) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(*config.parameters, ec))
            r.fail("parameters", "an existing fitted-model file (cargodyn fit-reduced; relative paths "
                                 "start at the scenario's folder)",
                   fmt::format("\"{}\" (file not found)", config.parameters->string()));
        read_fitted_file(*config.parameters, liquid, config);
    }
    r.finish();
    return config;
}

std::string fitted_file_text(const std::string& comment, const std::vector<FittedCompartment>& liquid,
                             const std::array<double, 3>& inertia_factors) {
    std::string text = comment + "kind = \"liquid\"\n";
    text += fmt::format("# the liquid's moments of inertia about its centre over the frozen liquid's\n"
                        "roll_inertia_factor = {}\npitch_inertia_factor = {}\nyaw_inertia_factor = {}\n",
                        inertia_factors[0], inertia_factors[1], inertia_factors[2]);
    for (std::size_t k = 0; k < liquid.size(); ++k)
        for (const char* direction : {"along", "across"}) {
            const auto& modes = std::string(direction) == "along" ? liquid[k].along : liquid[k].across;
            for (std::size_t n = 0; n < modes.size(); ++n) {
                const cargo::SloshMode& m = modes[n];
                text += fmt::format(
                    "\n[compartment_{}.{}_{}]\nfrequency_hz = {}\nmass = {}            # [kg]\n"
                    "height = {}          # [m] above the compartment's settled centre of gravity\n"
                    "damping_ratio = {}\n",
                    k + 1, direction, n + 1, m.frequency / two_pi, m.mass, m.height, m.damping_ratio);
            }
        }
    return text;
}

std::string fitted_file_text(const std::string& comment, const cargo::HeapParameters& h) {
    return comment + fmt::format(
                         "kind = \"granular\"\nfriction = {}\nclearance_along = {}      # [m]\n"
                         "clearance_across = {}     # [m]\nstop_frequency_hz = {}\nrestitution = {}\n"
                         "repose_angle_along_deg = {}\nrepose_angle_across_deg = {}\nflowing_fraction = {}\n",
                         h.friction, h.clearance_along, h.clearance_across, h.stop_frequency_hz,
                         h.restitution, h.repose_angle_along_deg, h.repose_angle_across_deg, h.flowing_fraction);
}

}  // namespace cargodyn::scenario
