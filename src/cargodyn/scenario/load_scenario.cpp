// Scenario loader: one function per top-level table, each reading every key it allows through
// TableReader and calling finish() so that unknown or misspelt keys are reported with their line.
// Rules between keys (fill fraction or mass, keys of the chosen kind) are checked here too.

#include "cargodyn/scenario/load_scenario.hpp"
#include "cargodyn/scenario/reduced_tables.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/table_reader.hpp"
#include "cargodyn/sph/sph_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace cargodyn::scenario {
namespace {

/// Keys that belong to one value of a selector key ("shape", "kind", "law").
struct KindKeys {
    std::string kind;
    std::vector<std::string> keys;
};

bool contains(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

std::string joined(const std::vector<std::string>& items, const char* before = "",
                   const char* after = "") {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i)
        s += fmt::format("{}{}{}{}", i ? ", " : "", before, items[i], after);
    return s;
}

std::vector<std::string> kinds_of(const std::vector<KindKeys>& kinds) {
    std::vector<std::string> names;
    for (const auto& k : kinds) names.push_back(k.kind);
    return names;
}

/// Reject a key that belongs to another value of the selector than the chosen one, naming the
/// keys that are valid for the chosen value (a key for "sine" in a "rest" motion, say).
void check_kind_keys(const TableReader& reader, const std::string& selector,
                     const std::string& chosen, const std::vector<KindKeys>& kinds,
                     const std::vector<std::string>& common) {
    std::vector<std::string> valid = common;
    for (const auto& k : kinds)
        if (k.kind == chosen) valid.insert(valid.end(), k.keys.begin(), k.keys.end());

    for (const auto& k : kinds) {
        if (k.kind == chosen) continue;
        for (const auto& key : k.keys) {
            if (contains(valid, key) || !reader.has(key)) continue;
            reader.fail(
                key,
                fmt::format("a key valid for {} = \"{}\" ({})", selector, chosen, joined(valid)),
                fmt::format("'{}', which belongs to {} = \"{}\"", key, selector, k.kind));
        }
    }
}

/// An array of three numbers that must be present.
std::array<double, 3> required_vector3(TableReader& reader, const std::string& key, Range range) {
    if (!reader.has(key))
        reader.fail(key, "an array of three numbers, each " + range.describe(),
                    "nothing (the key is required)");
    return reader.vector3(key, {0, 0, 0}, range);
}

/// A path to a file that must exist; the message gives the path as resolved.
std::filesystem::path existing_file(TableReader& reader, const std::string& key, const char* what) {
    const std::filesystem::path p = reader.path(key);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        reader.fail(
            key,
            fmt::format("an existing {} (relative paths start at the scenario's folder)", what),
            fmt::format("\"{}\" (file not found)", p.string()));
    return p;
}

/// The sub-table `key` of `parent`, which must be present; `hint` says what it holds.
TableReader required_table(TableReader& parent, const std::string& key, const char* hint) {
    std::optional<TableReader> t = parent.table(key);
    if (t) return *t;
    const std::string name = parent.name().empty() ? key : parent.name() + "." + key;
    throw ScenarioError(
        fmt::format("{}: missing table [{}] ({})", parent.file().string(), name, hint));
}

/// Interior length of one compartment along x [m], as geometry's tank builders make it.
double compartment_length(const TankConfig& tank) {
    return (tank.length - (tank.compartments - 1) * tank.baffle_thickness) / tank.compartments;
}

/// The smallest inner dimension a particle must fit in [m]; 0 for an STL tank (unknown here).
double smallest_tank_dimension(const TankConfig& tank) {
    const double compartment = compartment_length(tank);
    switch (tank.shape) {
        case TankShape::box:
            return std::min({compartment, tank.width, tank.height});
        case TankShape::cylinder:
            return std::min(compartment, 2.0 * tank.radius);
        case TankShape::stl:
            return 0.0;
    }
    return 0.0;
}

RunConfig read_run(TableReader r, const std::filesystem::path& file) {
    RunConfig run;
    run.name = r.string("name", file.stem().string());
    const bool name_ok =
        !run.name.empty() && std::all_of(run.name.begin(), run.name.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
        });
    if (!name_ok)
        r.fail("name", "a non-empty name of letters, digits, '_', '-' and '.'",
               fmt::format("\"{}\"", run.name));
    run.duration = r.number("duration", Range::positive("s"));
    run.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, 9'007'199'254'740'992LL));
    run.threads = static_cast<int>(r.integer("threads", 0, 0, 4096));
    r.finish();
    return run;
}

TankConfig read_tank(TableReader r) {
    static const std::vector<KindKeys> shapes = {
        {"box", {"length", "width", "height", "compartments", "baffle_thickness"}},
        {"cylinder", {"radius", "length", "segments", "compartments", "baffle_thickness"}},
        {"stl", {"mesh"}},
    };
    TankConfig tank;
    const std::string shape = r.keyword("shape", kinds_of(shapes));
    check_kind_keys(r, "shape", shape, shapes, {"shape", "reference_point"});

    // dimensions of the chosen shape
    if (shape == "box") {
        tank.shape = TankShape::box;
        tank.length = r.number("length", Range::positive("m"));
        tank.width = r.number("width", Range::positive("m"));
        tank.height = r.number("height", Range::positive("m"));
    } else if (shape == "cylinder") {
        tank.shape = TankShape::cylinder;
        tank.radius = r.number("radius", Range::positive("m"));
        tank.length = r.number("length", Range::positive("m"));
        tank.segments = static_cast<int>(r.integer("segments", tank.segments, 8, 1024));
    } else {
        tank.shape = TankShape::stl;
        tank.mesh = existing_file(r, "mesh", "STL file");
    }

    // transverse baffles split the length into equal compartments
    if (shape != "stl") {
        tank.compartments = static_cast<int>(r.integer("compartments", 1, 1, 16));
        tank.baffle_thickness =
            r.number("baffle_thickness", tank.baffle_thickness, Range::positive("m"));
        const double interior = compartment_length(tank);
        if (tank.compartments > 1 && !(tank.baffle_thickness < interior))
            r.fail(
                "baffle_thickness",
                fmt::format("less than the interior length of a compartment, {:.6g} m ((length - "
                            "(compartments - 1) baffle_thickness) / compartments)",
                            interior),
                fmt::format("{} m", tank.baffle_thickness));
    }

    if (r.has("reference_point"))
        tank.reference_point = r.vector3("reference_point", {0, 0, 0}, Range::any("m"));
    r.finish();
    return tank;
}

/// `smallest_dimension` of the tank [m] bounds the particle diameter (0: not checked).
GranularConfig read_granular(TableReader r, double smallest_dimension) {
    // each law's keys, from its leaf's declaration
    std::vector<KindKeys> laws;
    dem::ContactLaws::for_each(
        [&]<class Law>() { laws.push_back({Law::keyword, keys_of(Law::parameters)}); });
    GranularConfig g;
    g.law = r.keyword("law", kinds_of(laws));
    check_kind_keys(r, "law", g.law, laws,
                    {"law", "radius", "density", "restitution", "friction", "wall_friction",
                     "rolling_friction", "time_step", "time_step_safety", "skin"});

    // particles and the parameters every law shares
    g.radius = r.number("radius", Range::positive("m"));
    if (smallest_dimension > 0.0 && !(2.0 * g.radius < smallest_dimension))
        r.fail("radius",
               fmt::format("a particle diameter below the smallest tank or compartment dimension "
                           "{:.6g} m",
                           smallest_dimension),
               fmt::format("{} m (diameter {} m)", g.radius, 2.0 * g.radius));
    g.density = r.number("density", Range::positive("kg/m^3"));
    g.restitution = r.number("restitution", g.restitution, {0.0, 1.0, true, false, ""});
    g.friction = r.number("friction", g.friction, Range::non_negative());
    g.wall_friction = r.number("wall_friction", g.friction, Range::non_negative());
    g.rolling_friction = r.number("rolling_friction", g.rolling_friction, Range::non_negative());

    // parameters of the chosen law
    dem::with_contact_law(g.law, [&]<class Law>() {
        read_parameters(r, Law::parameters,
                        std::get<typename Law::Parameters>(g.law_parameters));
    });

    // time stepping and neighbour search
    g.time_step = r.optional_number("time_step", Range::positive("s"));
    g.time_step_safety =
        r.number("time_step_safety", g.time_step_safety, {0.0, 1.0, true, false, ""});
    g.skin = r.number("skin", g.skin, Range::non_negative("m"));
    r.finish();
    return g;
}

/// `smallest_dimension` of the tank [m] bounds the spacing (0: not checked).
LiquidConfig read_liquid(TableReader r, double smallest_dimension) {
    // each wall method's keys, from its leaf's declaration
    std::vector<KindKeys> walls;
    sph::WallMethods::for_each(
        [&]<class Method>() { walls.push_back({std::string(Method::keyword), keys_of(Method::parameters)}); });
    LiquidConfig l;
    l.wall = r.keyword("wall", l.wall, kinds_of(walls));
    check_kind_keys(r, "wall", l.wall, walls,
                    {"wall", "spacing", "density", "speed_of_sound", "gamma", "kernel",
                     "smoothing_ratio", "artificial_viscosity", "density_diffusion",
                     "kinematic_viscosity", "courant", "integrator"});

    // the particles: spacing, reference density, equation of state
    l.spacing = r.number("spacing", Range::positive("m"));
    if (smallest_dimension > 0.0 && !(4.0 * l.spacing <= smallest_dimension))
        r.fail("spacing",
               fmt::format("at most a quarter of the smallest tank or compartment dimension, "
                           "{:.6g} m (four particles across)",
                           0.25 * smallest_dimension),
               fmt::format("{} m", l.spacing));
    l.density = r.number("density", l.density, Range::positive("kg/m^3"));
    l.speed_of_sound = r.number("speed_of_sound", Range::positive("m/s"));
    l.gamma = r.number("gamma", l.gamma, {1.0, 1e300, false, false, ""});

    // kernel and the SPH terms
    const auto kernels = sph::kernel_keywords();
    l.kernel = r.keyword("kernel", l.kernel, std::vector<std::string>(kernels.begin(), kernels.end()));
    l.smoothing_ratio = r.number("smoothing_ratio", l.smoothing_ratio, Range::closed(1.0, 2.5));
    l.artificial_viscosity =
        r.number("artificial_viscosity", l.artificial_viscosity, Range::non_negative());
    l.density_diffusion =
        r.number("density_diffusion", l.density_diffusion, Range::closed(0.0, 1.0));
    l.kinematic_viscosity =
        r.number("kinematic_viscosity", l.kinematic_viscosity, Range::non_negative("m^2/s"));
    l.courant = r.number("courant", l.courant, {0.0, 0.5, true, false, ""});
    const auto integrators = sph::integrator_keywords();
    l.integrator = r.keyword("integrator", l.integrator,
                             std::vector<std::string>(integrators.begin(), integrators.end()));

    // the wall method's own parameters
    sph::with_wall_method(l.wall, [&]<class Method>() {
        read_parameters(r, Method::parameters,
                        std::get<typename Method::Parameters>(l.wall_parameters));
    });
    r.finish();
    return l;
}

CargoConfig read_cargo(TableReader r, const TankConfig& tank) {
    static const std::vector<KindKeys> models = {
        {"granular", {"jitter", "solid_fraction", "granular"}},
        {"rigid", {"jitter", "solid_fraction", "granular", "liquid"}},
        {"reduced", {"jitter", "solid_fraction", "granular", "liquid", "reduced"}},
        {"liquid", {"liquid"}},
    };
    CargoConfig cargo;
    const std::string model = r.keyword("model", "granular", kinds_of(models));
    check_kind_keys(r, "model", model, models, {"model", "fill_fraction", "mass", "checkpoint"});
    cargo.model = model == "rigid"     ? CargoModelKind::rigid
                  : model == "reduced" ? CargoModelKind::reduced
                  : model == "liquid"  ? CargoModelKind::liquid
                                       : CargoModelKind::granular;
    cargo.settles_as = cargo.model == CargoModelKind::liquid ? CargoModelKind::liquid : CargoModelKind::granular;

    // exactly one of fill fraction and mass sets the amount
    cargo.fill_fraction = r.optional_number("fill_fraction", {0.0, 1.0, true, false, ""});
    cargo.mass = r.optional_number("mass", Range::positive("kg"));
    if (cargo.fill_fraction && cargo.mass)
        r.fail("mass", "only one of 'cargo.fill_fraction' and 'cargo.mass'", "both");
    if (!cargo.fill_fraction && !cargo.mass)
        r.fail_table(
            "needs one of 'fill_fraction' (a number in (0, 1]) or 'mass' (a number "
            "> 0 [kg]), found neither");

    cargo.checkpoint = r.optional_path("checkpoint");
    // a rigid (or reduced) cargo stands for a settled granular or liquid one: its table says which
    const bool stands_for = cargo.model == CargoModelKind::rigid || cargo.model == CargoModelKind::reduced;
    if (stands_for && r.has("liquid")) {
        if (r.has("granular"))
            r.fail("liquid", fmt::format("one of [cargo.granular] and [cargo.liquid] for model = \"{}\"", model),
                   "both");
        cargo.settles_as = CargoModelKind::liquid;
    }
    if (cargo.model == CargoModelKind::liquid || cargo.settles_as == CargoModelKind::liquid) {
        cargo.liquid = read_liquid(
            required_table(r, "liquid", "particle spacing, speed of sound and the SPH terms"),
            smallest_tank_dimension(tank));
    } else {
        cargo.jitter = r.number("jitter", cargo.jitter, {0.0, 0.5, false, true, ""});
        // between a loose gas and the densest random packing of equal spheres (about 0.64; the
        // walls order a poured bed up to about 0.67): what the poured fill can be asked for
        cargo.solid_fraction = r.optional_number("solid_fraction", Range::closed(0.5, 0.7));
        cargo.granular =
            read_granular(required_table(r, "granular", "particle radius, density and contact law"),
                          smallest_tank_dimension(tank));
    }
    if (cargo.model == CargoModelKind::reduced) cargo.reduced = read_reduced(r.table("reduced"), cargo);
    r.finish();
    return cargo;
}

SettlingConfig read_settling(TableReader r, CargoModelKind settles_as) {
    SettlingConfig s = default_settling(settles_as);
    s.damping_boost = r.number("damping_boost", s.damping_boost, Range::non_negative("1/s"));
    s.energy_rate_threshold =
        r.number("energy_rate_threshold", s.energy_rate_threshold, Range::positive("1/s"));
    s.max_time = r.number("max_time", s.max_time, Range::positive("s"));
    s.min_time =
        r.number("min_time", std::min(s.min_time, s.max_time), Range::closed(0.0, s.max_time, "s"));
    s.drift_threshold = r.number("drift_threshold", s.drift_threshold, Range::positive("1/s"));
    r.finish();
    return s;
}

MotionConfig read_motion(TableReader r) {
    static const std::vector<KindKeys> kinds = {
        {"rest", {}},
        {"constant_acceleration", {"acceleration", "ramp_time", "initial_velocity"}},
        {"sine", {"amplitude", "frequency"}},
        {"roll_sine", {"roll_amplitude_deg", "frequency", "roll_axis_point"}},
        {"table", {"table"}},
    };
    MotionConfig m;
    const std::string kind = r.keyword("kind", kinds_of(kinds));
    check_kind_keys(r, "kind", kind, kinds, {"kind"});

    if (kind == "rest") {
        m.kind = MotionKind::rest;
    } else if (kind == "constant_acceleration") {
        m.kind = MotionKind::constant_acceleration;
        m.acceleration = required_vector3(r, "acceleration", Range::any("m/s^2"));
        m.ramp_time = r.number("ramp_time", m.ramp_time, Range::non_negative("s"));
        m.initial_velocity = r.vector3("initial_velocity", m.initial_velocity, Range::any("m/s"));
    } else if (kind == "sine") {
        m.kind = MotionKind::sine;
        m.amplitude = required_vector3(r, "amplitude", Range::any("m"));
        m.frequency = r.number("frequency", Range::positive("Hz"));
    } else if (kind == "roll_sine") {
        m.kind = MotionKind::roll_sine;
        const double deg = r.number("roll_amplitude_deg", {0.0, 90.0, true, false, "deg"});
        m.roll_amplitude = deg * std::numbers::pi / 180.0;
        m.frequency = r.number("frequency", Range::positive("Hz"));
        m.roll_axis_point = r.vector3("roll_axis_point", m.roll_axis_point, Range::any("m"));
    } else {
        m.kind = MotionKind::table;
        m.table = existing_file(r, "table", "CSV file");
    }
    r.finish();
    return m;
}


/// Every top-level key must be a known table; the error lists them.
void check_top_level(const toml::table& root, const std::filesystem::path& file) {
    std::vector<std::string> valid = cargo_tables;
    valid.insert(valid.end(), deferred_tables.begin(), deferred_tables.end());
    for (const auto& [k, node] : root) {
        const std::string key(k.str());
        if (contains(valid, key)) continue;
        throw ScenarioError(
            fmt::format("{}:{}: unknown {} '{}' at top level: expected one of the tables {}",
                        file.string(), node.source().begin.line, node.is_table() ? "table" : "key",
                        key, joined(valid, "[", "]")));
    }
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file) { return load_scenario(parse_toml_file(file), file); }

Scenario load_scenario(const toml::table& root, const std::filesystem::path& file) {
    Scenario s;
    s.file = file;
    check_top_level(root, file);
    TableReader top(root, file, "");

    // tables of a coupled run are recognised and left to the vehicle code
    std::vector<std::pair<std::uint32_t, std::string>> deferred;
    for (const auto& [k, node] : root) {
        const std::string key(k.str());
        if (contains(deferred_tables, key) && top.table(key))
            deferred.emplace_back(node.source().begin.line, key);
    }
    std::sort(deferred.begin(), deferred.end());
    for (const auto& [line, key] : deferred) s.vehicle_tables.push_back(key);
    s.has_vehicle = contains(s.vehicle_tables, "vehicle");
    for (const char* needs_vehicle : {"manoeuvre", "driver"})
        if (!s.has_vehicle && contains(s.vehicle_tables, needs_vehicle))
            top.fail(needs_vehicle, "a [vehicle] table alongside it",
                     fmt::format("[{}] without [vehicle]", needs_vehicle));

    // a vehicle run may carry its load in the vehicle model: then neither [tank] nor [cargo]
    s.has_cargo = !s.has_vehicle || top.has("tank") || top.has("cargo");
    s.run = read_run(required_table(top, "run", "at least 'duration'"), file);
    if (s.has_cargo) {
        s.tank = read_tank(required_table(top, "tank", "'shape' and its dimensions"));
        s.cargo = read_cargo(
            required_table(top, "cargo",
                           "'fill_fraction' or 'mass', and [cargo.granular] or [cargo.liquid]"),
            s.tank);
    }
    if (s.has_cargo) s.settling = default_settling(s.cargo.settles_as);
    if (auto t = top.table("settling")) {
        if (!s.has_cargo)
            top.fail("settling", "no [settling] in a run without [tank] and [cargo]",
                     "a [settling] table");
        s.settling = read_settling(*t, s.cargo.settles_as);
    }
    if (auto t = top.table("output")) s.output = read_output(*t);

    // prescribed motion (cargo alone) or a vehicle (coupled run), never both
    std::optional<TableReader> motion = top.table("motion");
    if (motion && s.has_vehicle)
        top.fail("motion", "either [motion] (cargo alone) or [vehicle] (coupled run)", "both");
    // a cargo served to another program (`cargodyn serve`, an FMU) may have [coupling] alone
    if (!motion && !s.has_vehicle && !top.has("coupling"))
        throw ScenarioError(
            fmt::format("{}: missing table [motion] (a cargo-only run prescribes "
                        "the tank motion; a coupled run has [vehicle] instead; a cargo "
                        "served to another program has [coupling])",
                        file.string()));
    if (motion) s.motion = read_motion(*motion);

    // the vehicle side, from the same parsed file: truck, manoeuvre, driver, coupling
    if (s.has_vehicle) {
        s.vehicle = read_vehicle_scenario(root, file, s.output);
        s.vehicle->name = s.run.name;  // with its default, the file's stem (the vehicle reader's is "run")
    }
    // a served cargo may have [coupling] (interval, token) without a vehicle of its own
    if (s.has_vehicle || top.has("coupling")) s.coupling = read_coupling(root, file);
    return s;
}

}  // namespace cargodyn::scenario
