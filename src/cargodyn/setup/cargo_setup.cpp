#include "cargodyn/setup/cargo_setup.hpp"

#include "cargodyn/cargo/granular_cargo_model.hpp"
#include "cargodyn/cargo/liquid_cargo_model.hpp"
#include "cargodyn/cargo/packing.hpp"
#include "cargodyn/cargo/rigid_cargo_model.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/geometry/stl.hpp"
#include "cargodyn/geometry/tank_builders.hpp"
#include "cargodyn/io/checkpoint.hpp"
#include "cargodyn/io/liquid_checkpoint.hpp"
#include "cargodyn/setup/reduced_setup.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

namespace cargodyn::setup {

using scenario::Scenario;

geometry::TriangleMesh make_tank(const Scenario& s) {
    const auto& t = s.tank;
    geometry::TriangleMesh mesh;
    std::string name;
    switch (t.shape) {
        case scenario::TankShape::box:
            mesh = geometry::make_box_tank(t.length, t.width, t.height, t.compartments, t.baffle_thickness);
            name = "box tank";
            break;
        case scenario::TankShape::cylinder:
            mesh = geometry::make_cylinder_tank(t.radius, t.length, t.compartments, t.baffle_thickness, t.segments);
            name = "cylinder tank";
            break;
        case scenario::TankShape::stl:
            mesh = geometry::read_stl(t.mesh);
            name = t.mesh.string();
            break;
    }
    geometry::check_closed_and_oriented(mesh, name);
    // builders centre the tank on the origin; an STL's default reference is its volume centroid
    Vec3 reference = Vec3::Zero();
    if (t.reference_point)
        reference = Vec3((*t.reference_point)[0], (*t.reference_point)[1], (*t.reference_point)[2]);
    else if (t.shape == scenario::TankShape::stl)
        reference = geometry::volume_centroid(mesh);
    geometry::translate(mesh, -reference);
    return mesh;
}

dem::DemConfig make_dem_config(const scenario::GranularConfig& g) {
    dem::Material m;
    m.density = g.density;
    m.laws = g.law_parameters;
    m.restitution = g.restitution;
    m.friction = g.friction;
    m.wall_friction = g.wall_friction;
    m.rolling_friction = g.rolling_friction;
    dem::DemConfig c;
    c.materials = {m};
    c.law = g.law;
    c.skin = g.skin;
    return c;
}

cargo::FillSpec make_fill(const Scenario& s) {
    cargo::FillSpec f;
    f.radius = s.cargo.granular.radius;
    f.density = s.cargo.granular.density;
    f.fill_fraction = s.cargo.fill_fraction;
    f.mass = s.cargo.mass;
    f.jitter = s.cargo.jitter;
    f.seed = s.run.seed;
    return f;
}

sph::SphConfig make_sph_config(const scenario::LiquidConfig& l) {
    sph::SphConfig c;
    c.spacing = l.spacing;
    c.density = l.density;
    c.speed_of_sound = l.speed_of_sound;
    c.gamma = l.gamma;
    c.smoothing_ratio = l.smoothing_ratio;
    c.kernel = l.kernel;
    c.artificial_viscosity = l.artificial_viscosity;
    c.kinematic_viscosity = l.kinematic_viscosity;
    c.density_diffusion = l.density_diffusion;
    c.courant = l.courant;
    c.integrator = l.integrator;
    c.wall = l.wall;
    c.wall_parameters = l.wall_parameters;
    return c;
}

cargo::LiquidFillSpec make_liquid_fill(const Scenario& s) {
    cargo::LiquidFillSpec f;
    f.fill_fraction = s.cargo.fill_fraction;
    f.mass = s.cargo.mass;
    return f;
}

double time_step(const Scenario& s) {
    if (s.cargo.settles_as == scenario::CargoModelKind::liquid) return 0.0;  // adaptive (sph.md)
    const auto& g = s.cargo.granular;
    if (g.time_step) return *g.time_step;
    return dem::stable_time_step(make_dem_config(g), g.radius, g.time_step_safety);
}

std::unique_ptr<cargo::PrescribedMotion> make_motion(const scenario::MotionConfig& m) {
    const auto vec = [](const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); };
    switch (m.kind) {
        case scenario::MotionKind::rest: return cargo::make_rest_motion();
        case scenario::MotionKind::constant_acceleration:
            return cargo::make_constant_acceleration(vec(m.acceleration), m.ramp_time, vec(m.initial_velocity));
        case scenario::MotionKind::sine: return cargo::make_sine_motion(vec(m.amplitude), m.frequency);
        case scenario::MotionKind::roll_sine:
            return cargo::make_roll_sine(m.roll_amplitude, m.frequency, vec(m.roll_axis_point));
        case scenario::MotionKind::table: return cargo::make_table_motion(m.table);
    }
    return cargo::make_rest_motion();
}

cargo::SettlingParams make_settling(const scenario::SettlingConfig& s) {
    cargo::SettlingParams p;
    p.damping_rate = s.damping_boost;
    p.energy_rate_threshold = s.energy_rate_threshold;
    p.max_time = s.max_time;
    p.min_time = s.min_time;
    p.drift_threshold = s.drift_threshold;
    return p;
}

namespace {

/// FNV-1a over bytes: stable across runs and builds (std::hash is not).
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ull) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
    return h;
}

/// A hash of the tank mesh as the cargo sees it, in the tank frame: it changes with the builder's
/// dimensions, the STL file's contents (not its path) and the reference point the mesh is
/// shifted by, which is everything about the tank that the settled particles depend on.
std::uint64_t tank_hash(const Scenario& s) {
    const auto mesh = make_tank(s);
    std::uint64_t h = fnv1a(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vec3));
    h = fnv1a(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]), h);
    return fnv1a(mesh.region.data(), mesh.region.size() * sizeof(int), h);
}

/// The law and its own parameters, every digit ("hertz_mindlin young_modulus=5000000 ...").
std::string law_parameters_text(const scenario::GranularConfig& g) {
    std::string text = g.law;
    dem::for_each_law_parameter(g.law, g.law_parameters, [&](const auto& d, double v) {
        text += fmt::format(" {}={}", d.key, v);
    });
    return text;
}

/// The wall method and its own parameters, every digit.
std::string wall_text(const scenario::LiquidConfig& l) {
    std::string text = l.wall;
    sph::for_each_wall_parameter(l.wall, l.wall_parameters, [&](const auto& d, double v) {
        text += fmt::format(" {}={}", d.key, v);
    });
    return text;
}

}  // namespace

std::string fingerprint(const Scenario& s) {
    // Every input that changes the settled state, and nothing else (not the run's duration, its
    // motion, vehicle or output): the tank as meshed in the tank frame, the fill, the particle
    // model and the settling. The shape's numbers stay readable beside the mesh hash.
    const auto& t = s.tank;
    const std::string tank = fmt::format(
        "tank shape={} l={} w={} h={} r={} n={} baffle={} seg={} mesh={:016x}", static_cast<int>(t.shape),
        t.length, t.width, t.height, t.radius, t.compartments, t.baffle_thickness, t.segments, tank_hash(s));
    // v3 of the liquid's settling: it also waits for its centre of gravity to stop moving
    const bool liquid = s.cargo.settles_as == scenario::CargoModelKind::liquid;
    const std::string settling =
        fmt::format("settling v{} c={} thr={} tmax={} tmin={}{}", liquid ? 3 : 2, s.settling.damping_boost,
                    s.settling.energy_rate_threshold, s.settling.max_time, s.settling.min_time,
                    liquid ? fmt::format(" drift={}", s.settling.drift_threshold) : std::string());
    if (s.cargo.settles_as == scenario::CargoModelKind::liquid) {
        const auto& l = s.cargo.liquid;
        return fmt::format(
            "{}; cargo liquid fill={} mass={}; sph dx={} rho={} c0={} gamma={} kernel={} h/dx={} "
            "alpha={} delta={} nu={} C={} integrator={} wall={}; {}",
            tank, s.cargo.fill_fraction.value_or(-1), s.cargo.mass.value_or(-1), l.spacing, l.density,
            l.speed_of_sound, l.gamma, l.kernel, l.smoothing_ratio, l.artificial_viscosity,
            l.density_diffusion, l.kinematic_viscosity, l.courant, l.integrator, wall_text(l),
            settling);
    }
    const auto& g = s.cargo.granular;
    // the skin sets when the neighbour lists are rebuilt, and with them the particles' order
    // and the order of the force sums: it changes the settled state's bits
    // a poured fill adds its word; the lattice fill's key stays what it was before pouring existed
    const std::string poured =
        s.cargo.solid_fraction ? fmt::format(" poured={}", *s.cargo.solid_fraction) : std::string();
    return fmt::format(
        "{}; cargo fill={} mass={} jitter={} seed={}{}; granular r={} rho={} e={} mu={} muw={} "
        "mur={} law={} dt={} skin={}; {}",
        tank, s.cargo.fill_fraction.value_or(-1), s.cargo.mass.value_or(-1), s.cargo.jitter, s.run.seed,
        poured, g.radius, g.density, g.restitution, g.friction, g.wall_friction, g.rolling_friction,
        law_parameters_text(g), time_step(s), g.skin, settling);
}

std::filesystem::path settled_cache_file(const Scenario& s) {
    std::filesystem::path dir;
    if (const char* env = std::getenv("CARGODYN_CACHE_DIR"))
        dir = env;
    else if (const char* xdg = std::getenv("XDG_CACHE_HOME"))
        dir = std::filesystem::path(xdg) / "cargodyn";
    else
        dir = std::filesystem::path(std::getenv("HOME") ? std::getenv("HOME") : "/tmp") / ".cache" / "cargodyn";
    const std::string key = fingerprint(s);
    return dir / "settled" / fmt::format("{:016x}.ckpt", fnv1a(key.data(), key.size()));
}

namespace {

/// The settled state to start from: the scenario's checkpoint, else the cache file when it was
/// made from exactly this tank, cargo and settling (`cached_fingerprint` reads it), else none.
template <class ReadFingerprint>
std::optional<std::filesystem::path> settled_source(const Scenario& s, const std::filesystem::path& cache,
                                                    ReadFingerprint&& cached_fingerprint, bool& from_cache) {
    std::optional<std::filesystem::path> source = s.cargo.checkpoint;
    if (!source && std::filesystem::exists(cache)) {
        try {
            if (cached_fingerprint() == fingerprint(s)) source = cache;
        } catch (const IoError&) {
        }
        from_cache = source.has_value();
    }
    return source;
}

/// Cache a freshly settled state (`write` writes it) and warn when settling did not converge.
template <class Write>
void finish_settling(const std::filesystem::path& cache, Write&& write, const cargo::SettlingResult& settling,
                     const cargo::SettlingParams& params, bool quiet) {
    try {
        std::filesystem::create_directories(cache.parent_path());
        write();
    } catch (const std::exception&) {
        // the cache is an optimisation; a read-only home must not fail the run
    }
    if (!settling.converged && !quiet)
        fmt::print(stderr,
                   "cargodyn: warning: settling reached max_time = {} s before the kinetic "
                   "energy rate fell below {} (now {:.3g}){}; the state is used as it is\n",
                   params.max_time, params.energy_rate_threshold, settling.energy_rate,
                   settling.drift > 0.0 ? fmt::format(" and the drift below {} (now {:.3g})",
                                                      params.drift_threshold, settling.drift)
                                        : std::string());
}

/// The liquid counterpart of make_settled_cargo: checkpoint, cache, or fill and settle.
SettledCargo make_settled_liquid(const Scenario& s, bool quiet) {
    const auto tank = make_tank(s);
    const auto config = make_sph_config(s.cargo.liquid);
    SettledCargo out;
    const auto cache = settled_cache_file(s);
    const auto source = settled_source(
        s, cache, [&] { return io::read_liquid_checkpoint(cache).fingerprint; }, out.facts.from_cache);
    if (source) {
        auto checkpoint = io::read_liquid_checkpoint(*source);
        auto liquid = std::make_unique<cargo::LiquidCargo>(tank, std::move(checkpoint.state), config);
        liquid->set_time(0.0);
        out.model = std::make_unique<cargo::LiquidCargoModel>(std::move(liquid));
        out.facts.from_checkpoint = true;
        out.facts.converged = true;
        return out;
    }
    auto liquid = std::make_unique<cargo::LiquidCargo>(tank, cargo::fill_liquid(tank, config, make_liquid_fill(s)),
                                                       config);
    const auto params = make_settling(s.settling);
    Progress progress(fmt::format("settling {} SPH particles", liquid->particles().size()), params.max_time,
                      quiet);
    const auto settling = cargo::settle(*liquid, params, [&](double t) { progress.update(t); });
    progress.finish();
    finish_settling(
        cache, [&] { io::write_liquid_checkpoint(cache, *liquid, fingerprint(s)); }, settling, params, quiet);
    out.facts = {settling.time, settling.converged, settling.kinetic_energy, false, false};
    out.model = std::make_unique<cargo::LiquidCargoModel>(std::move(liquid));
    return out;
}

}  // namespace

std::string check_checkpoint(const Scenario& s) {
    const auto& file = *s.cargo.checkpoint;
    const std::string made_with = s.cargo.settles_as == scenario::CargoModelKind::liquid
                                      ? io::read_liquid_checkpoint(file).fingerprint
                                      : io::read_checkpoint(file).fingerprint;
    const std::string wanted = fingerprint(s);
    if (made_with == wanted) return "";
    // the fingerprints are "key=value" words: name the ones that differ
    const auto words = [](const std::string& text) {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string w; in >> w;) out.push_back(w);
        return out;
    };
    const auto a = words(made_with), b = words(wanted);
    std::string differences;
    for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
        const std::string x = k < a.size() ? a[k] : "(none)", y = k < b.size() ? b[k] : "(none)";
        if (x != y) differences += fmt::format("{}{} in the checkpoint, {} here", differences.empty() ? "" : "; ", x, y);
    }
    return differences.empty() ? "the fingerprints differ" : differences;
}

namespace {

/// The spheres settling starts from: the lattice fill, or the poured bed of the stated solid
/// fraction (already at rest: settling then only confirms it).
particles::ParticleSet initial_bed(const Scenario& s, const geometry::TriangleMesh& tank,
                                   const dem::DemConfig& config, double dt,
                                   const cargo::SettlingParams& params, bool quiet) {
    if (!s.cargo.solid_fraction) return cargo::fill_lattice(tank, make_fill(s));
    cargo::PourSpec spec;
    spec.solid_fraction = *s.cargo.solid_fraction;
    Progress progress(fmt::format("pouring to solid fraction {} (attempts)", spec.solid_fraction),
                      spec.max_attempts, quiet);
    const auto poured = cargo::pour_to_solid_fraction(
        tank, make_fill(s), config, dt, params, spec,
        [&](const cargo::PourAttempt& a) {
            if (quiet) return;
            if (std::isnan(a.solid_fraction))
                fmt::print(stderr, "\npour: at fill friction {:.3f} the bed is too loose to hold the spheres\n",
                           a.fill_friction);
            else
                fmt::print(stderr, "\npour: fill friction {:.3f} gives solid fraction {:.4f}\n", a.fill_friction,
                           a.solid_fraction);
        },
        [&](double attempts) { progress.update(attempts); });
    progress.finish();
    return poured.particles;
}

}  // namespace

SettledCargo make_settled_cargo(const Scenario& s, bool quiet) {
    if (s.cargo.settles_as == scenario::CargoModelKind::liquid) return make_settled_liquid(s, quiet);
    const auto tank = make_tank(s);
    const auto config = make_dem_config(s.cargo.granular);
    const double dt = time_step(s);
    SettledCargo out;
    const auto cache = settled_cache_file(s);
    const auto source = settled_source(
        s, cache,
        [&] {
            std::ifstream in(cache, std::ios::binary);
            return io::read_checkpoint(in, cache.string()).fingerprint;
        },
        out.facts.from_cache);
    if (source) {
        auto checkpoint = io::read_checkpoint(*source);
        auto set = checkpoint.particles;
        auto particles = std::make_unique<cargo::ParticleCargo>(tank, std::move(set), config, dt);
        io::restore_checkpoint(*particles, std::move(checkpoint));
        particles->set_time(0.0);
        out.model = std::make_unique<cargo::GranularCargoModel>(std::move(particles));
        out.facts.from_checkpoint = true;
        out.facts.converged = true;
        return out;
    }
    const auto params = make_settling(s.settling);
    auto particles = std::make_unique<cargo::ParticleCargo>(tank, initial_bed(s, tank, config, dt, params, quiet), config, dt);
    Progress progress(fmt::format("settling {} particles", particles->particles().size()), params.max_time, quiet);
    const auto settling = cargo::settle(*particles, params, [&](double t) { progress.update(t); });
    progress.finish();
    finish_settling(
        cache, [&] { io::write_checkpoint(cache, *particles, fingerprint(s)); }, settling, params, quiet);
    out.facts = {settling.time, settling.converged, settling.kinetic_energy, false, false};
    out.model = std::make_unique<cargo::GranularCargoModel>(std::move(particles));
    return out;
}

std::optional<cargo::PackingMeasure> settled_packing(const Scenario& s, std::filesystem::path* source_out) {
    if (!s.has_cargo || s.cargo.settles_as == scenario::CargoModelKind::liquid) return std::nullopt;
    const auto cache = settled_cache_file(s);
    bool from_cache = false;
    const auto source = settled_source(
        s, cache,
        [&] {
            std::ifstream in(cache, std::ios::binary);
            return io::read_checkpoint(in, cache.string()).fingerprint;
        },
        from_cache);
    if (!source) return std::nullopt;
    if (source_out) *source_out = *source;
    return cargo::measure_packing(make_tank(s), io::read_checkpoint(*source).particles);
}

std::unique_ptr<cargo::CargoModel> make_cargo_model(const Scenario& s, SettledCargo settled) {
    if (s.cargo.model == scenario::CargoModelKind::reduced) return make_reduced_model(s, *settled.model);
    if (s.cargo.model != scenario::CargoModelKind::rigid) return std::move(settled.model);
    return std::make_unique<cargo::RigidCargoModel>(settled.model->properties(), *settled.model->tank());
}

}  // namespace cargodyn::setup
