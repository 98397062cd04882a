// Human summary of a scenario for `cargodyn check`: one line per table, SI units.

#include "cargodyn/scenario/describe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cargodyn::scenario {
namespace {

/// Random close packing of equal spheres, about 0.64; 0.6 allows for the walls [-].
constexpr double packing_fraction = 0.6;

std::string vector_text(const std::array<double, 3>& a) {
    return fmt::format("[{}, {}, {}]", a[0], a[1], a[2]);
}

/// Cross-section of a horizontal cylinder of radius r filled to height h [m^2].
double circular_segment_area(double r, double h) {
    const double d = r - h;
    return r * r * std::acos(std::clamp(d / r, -1.0, 1.0)) -
           d * std::sqrt(std::max(0.0, 2.0 * r * h - h * h));
}

std::string tank_text(const TankConfig& t) {
    std::string s;
    switch (t.shape) {
        case TankShape::box:
            s = fmt::format("box {} x {} x {} m", t.length, t.width, t.height);
            break;
        case TankShape::cylinder:
            s = fmt::format("cylinder radius {} m, length {} m, {} segments", t.radius, t.length,
                            t.segments);
            break;
        case TankShape::stl:
            s = fmt::format("stl mesh {}", t.mesh.string());
            break;
    }
    if (t.shape != TankShape::stl) {
        s += fmt::format(", {} compartment{}", t.compartments, t.compartments > 1 ? "s" : "");
        if (t.compartments > 1) s += fmt::format(" (baffles {} m)", t.baffle_thickness);
    }
    if (t.reference_point) s += ", reference point " + vector_text(*t.reference_point) + " m";
    return s;
}

/// " key value unit, key value unit" of a model's declared parameters; `for_each` calls its
/// argument with each declaration and value (dem::for_each_law_parameter and the like).
template <class ForEach>
std::string parameter_list(const ForEach& for_each) {
    std::string s;
    const char* separator = " ";
    for_each([&](const auto& d, double value) {
        s += fmt::format("{}{} {:g}{}{}", separator, d.key, value, *d.unit ? " " : "", d.unit);
        separator = ", ";
    });
    return s;
}

std::string liquid_text(const Scenario& scenario) {
    const CargoConfig& c = scenario.cargo;
    const LiquidConfig& l = c.liquid;
    std::string s = c.model == CargoModelKind::rigid     ? "rigid (settled from liquid SPH)"
                    : c.model == CargoModelKind::reduced ? "reduced (settled from liquid SPH)"
                                                         : "liquid (SPH)";
    s += c.fill_fraction ? fmt::format(", fill fraction {}", *c.fill_fraction)
                         : fmt::format(", mass {} kg", *c.mass);
    s += fmt::format(", spacing {} m, density {} kg/m^3", l.spacing, l.density);
    if (const double n = estimated_particle_count(scenario); n > 0.0)
        s += fmt::format(", about {:.0f} particles", n);
    s += fmt::format("\n          {} h/dx {}, c0 {} m/s, gamma {}, alpha {}, delta {}, nu {} m^2/s, "
                     "courant {}, {} integrator",
                     l.kernel,
                     l.smoothing_ratio, l.speed_of_sound, l.gamma, l.artificial_viscosity,
                     l.density_diffusion, l.kinematic_viscosity, l.courant, l.integrator);
    s += "\n          wall " + l.wall;
    s += parameter_list([&](const auto& add) {
        sph::for_each_wall_parameter(l.wall, l.wall_parameters, add);
    });
    if (c.checkpoint) s += fmt::format("\n          checkpoint {}", c.checkpoint->string());
    if (c.model == CargoModelKind::reduced)
        s += c.reduced.parameters
                 ? fmt::format("\n          reduced: the fitted modes of {}", c.reduced.parameters->string())
                 : fmt::format("\n          reduced: {} modes per direction from theory, damping ratio {}",
                               c.reduced.modes, c.reduced.damping_ratio);
    return s;
}

/// The law and its own parameters, as its leaf declares them ("hertz_mindlin young_modulus 5e+06
/// Pa, poisson_ratio 0.3").
std::string law_text(const GranularConfig& g) {
    return g.law + parameter_list([&](const auto& add) {
               dem::for_each_law_parameter(g.law, g.law_parameters, add);
           });
}

std::string cargo_text(const Scenario& scenario) {
    const CargoConfig& c = scenario.cargo;
    if (c.settles_as == CargoModelKind::liquid) return liquid_text(scenario);
    const GranularConfig& g = c.granular;
    std::string s = c.model == CargoModelKind::rigid     ? "rigid (settled from granular)"
                    : c.model == CargoModelKind::reduced ? "reduced (settled from granular)"
                                                         : "granular";
    s += c.fill_fraction ? fmt::format(", fill fraction {}", *c.fill_fraction)
                         : fmt::format(", mass {} kg", *c.mass);
    s += fmt::format(", radius {} m, density {} kg/m^3", g.radius, g.density);
    if (const double n = estimated_particle_count(scenario); n > 0.0)
        s += fmt::format(", about {:.0f} particles", n);
    s += "\n          " + law_text(g);
    s += fmt::format(", e {}, mu {} (wall {}), rolling {}", g.restitution, g.friction,
                     g.wall_friction, g.rolling_friction);
    s += c.solid_fraction
             ? fmt::format("\n          poured to solid fraction {} (docs/models/packing.md)", *c.solid_fraction)
             : std::string("\n          lattice fill (face-centred cubic: settles dense, docs/models/packing.md)");
    if (c.checkpoint) s += fmt::format("\n          checkpoint {}", c.checkpoint->string());
    if (c.model == CargoModelKind::reduced) {
        const cargo::HeapParameters& h = c.reduced.heap;
        s += fmt::format("\n          reduced: friction {}, clearance {} / {} m, stop {} Hz, e {}, repose {} / {} deg, "
                         "flowing fraction {}{}",
                         h.friction, h.clearance_along, h.clearance_across, h.stop_frequency_hz,
                         h.restitution, h.repose_angle_along_deg, h.repose_angle_across_deg, h.flowing_fraction,
                         c.reduced.parameters ? " (fitted: " + c.reduced.parameters->string() + ")" : "");
    }
    return s;
}

std::string motion_text(const MotionConfig& m) {
    switch (m.kind) {
        case MotionKind::rest:
            return "rest";
        case MotionKind::constant_acceleration:
            return fmt::format("constant_acceleration {} m/s^2, ramp {} s, initial velocity {} m/s",
                               vector_text(m.acceleration), m.ramp_time,
                               vector_text(m.initial_velocity));
        case MotionKind::sine:
            return fmt::format("sine amplitude {} m at {} Hz", vector_text(m.amplitude),
                               m.frequency);
        case MotionKind::roll_sine:
            return fmt::format("roll_sine amplitude {} deg at {} Hz about an axis through {} m",
                               m.roll_amplitude * 180.0 / std::numbers::pi, m.frequency,
                               vector_text(m.roll_axis_point));
        case MotionKind::table:
            return fmt::format("table {}", m.table.string());
    }
    return "";
}

}  // namespace

double estimated_particle_count(const Scenario& scenario) {
    const CargoConfig& c = scenario.cargo;
    const TankConfig& t = scenario.tank;
    const bool liquid = c.settles_as == CargoModelKind::liquid;
    const double r = c.granular.radius;
    const double dx = c.liquid.spacing;
    // a liquid particle holds the volume dx^3 at the full packing of a cubic lattice
    const double particle_volume = liquid ? dx * dx * dx : 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double packing = liquid ? 1.0 : packing_fraction;
    if (c.mass) return *c.mass / ((liquid ? c.liquid.density : c.granular.density) * particle_volume);

    // filled volume of the compartments, baffles taken out of the length
    const double f = c.fill_fraction.value_or(0.0);
    const double length = t.length - (t.compartments - 1) * t.baffle_thickness;
    double filled = 0.0;
    switch (t.shape) {
        case TankShape::box:
            filled = length * t.width * t.height * f;
            break;
        case TankShape::cylinder:
            filled = length * circular_segment_area(t.radius, 2.0 * t.radius * f);
            break;
        case TankShape::stl:
            return 0.0;
    }
    return packing * filled / particle_volume;
}

std::string describe(const Scenario& s) {
    std::string out;
    out += fmt::format("scenario  {}\n", s.file.string());
    out += fmt::format("run       {}, duration {} s, seed {}, threads {}\n", s.run.name,
                       s.run.duration, s.run.seed,
                       s.run.threads > 0 ? fmt::format("{}", s.run.threads) : "all");
    if (s.has_cargo) {
        out += fmt::format("tank      {}\n", tank_text(s.tank));
        out += fmt::format("cargo     {}\n", cargo_text(s));
        out += fmt::format(
            "settling  {} s to {} s, damping boost {} 1/s, energy rate threshold {} 1/s{}\n",
            s.settling.min_time, s.settling.max_time, s.settling.damping_boost,
            s.settling.energy_rate_threshold,
            s.cargo.settles_as == CargoModelKind::liquid
                ? fmt::format(", drift threshold {} 1/s", s.settling.drift_threshold)
                : std::string());
    } else {
        out += "cargo     none in the scenario: the load is part of the vehicle model\n";
    }
    if (s.motion) out += fmt::format("motion    {}\n", motion_text(*s.motion));
    if (s.has_vehicle) {
        std::string tables;
        for (const auto& t : s.vehicle_tables) tables += fmt::format(" [{}]", t);
        out += fmt::format("vehicle   coupled run, tables{} (read by the vehicle code)\n", tables);
    }
    out += fmt::format("output    {} frames/s, {} samples/s, csv precision {}, figures {}\n",
                       s.output.frames_per_second, samples_per_second(s.output, s.has_vehicle),
                       s.output.csv_precision, s.output.figures ? "yes" : "no");
    return out;
}

}  // namespace cargodyn::scenario
