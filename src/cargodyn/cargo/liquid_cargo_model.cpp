#include "cargodyn/cargo/liquid_cargo_model.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/liquid_checkpoint.hpp"
#include "cargodyn/io/vtk_writer.hpp"
#include "cargodyn/sph/free_surface.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cargodyn::cargo {

namespace {

/// A new cargo in the state of `cargo` (particles, densities, still surface, time) whose SPH step
/// starts afresh, as one read from a checkpoint does.
std::unique_ptr<LiquidCargo> rebuilt(const LiquidCargo& cargo) {
    LiquidFill state{cargo.particles(), cargo.fluid(), cargo.fill_surface_height()};
    auto copy = std::make_unique<LiquidCargo>(cargo.tank(), std::move(state), cargo.sph().config(),
                                              cargo.gravity_world());
    copy->set_time(cargo.time());
    return copy;
}

}  // namespace

double max_density_deviation(const LiquidCargo& cargo) {
    const double rho0 = cargo.sph().config().density;
    double d = 0.0;
    for (double rho : cargo.fluid().density) d = std::max(d, std::abs(rho / rho0 - 1.0));
    return d;
}

LiquidCargoModel::LiquidCargoModel(std::unique_ptr<LiquidCargo> cargo) {
    if (!cargo) throw SimulationError("LiquidCargoModel needs a cargo");
    // a cargo that has stepped (settling) keeps the neighbour lists of an earlier build, and their
    // order is the order of the sums; rebuilt from its state alone, it continues exactly as the
    // same state read from the cache or cloned for a `cargodyn serve` session does, so a run
    // gives the same bits whether its settled state was just made or loaded, in process or over
    // TCP
    cargo_ = rebuilt(*cargo);
}

CargoProperties LiquidCargoModel::properties() const {
    const auto& set = cargo_->particles();
    CargoProperties p;
    p.mass = particles::total_mass(set);
    p.centre_of_gravity = particles::centre_of_mass(set);
    // point masses: a liquid particle has no rotational inertia of its own (inertia = 0)
    Mat3 inertia = Mat3::Zero();
    for (std::size_t i = 0; i < set.size(); ++i) {
        const Vec3 r = set.x[i] - p.centre_of_gravity;
        inertia += set.mass[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    p.inertia = inertia;
    p.particles = set.size();
    return p;
}

Wrench LiquidCargoModel::advance(const TankMotionInterval& interval) {
    if (!(interval.t_end > interval.t_begin))
        throw SimulationError(fmt::format("co-simulation: empty exchange interval [{}, {}] s",
                                          interval.t_begin, interval.t_end));
    // the cargo's clock is the interval's, so the last step lands on t_end bit for bit (a clock
    // that is off by more than round-off is refused by CargoModel::advance)
    const double t_begin = interval.t_begin;
    if (std::abs(t_begin - cargo_->time()) <= 1e-9 * std::max(1.0, std::abs(t_begin))) cargo_->set_time(t_begin);
    return CargoModel::advance(interval);
}

std::vector<std::uint8_t> LiquidCargoModel::save_state() const {
    std::ostringstream out(std::ios::binary);
    io::write_liquid_checkpoint(out, *cargo_, "co-simulation state");
    io::write_step_memory(out, cargo_->step_memory());
    const std::string bytes = out.str();
    return {bytes.begin(), bytes.end()};
}

void LiquidCargoModel::restore_state(std::span<const std::uint8_t> state) {
    std::istringstream in(std::string(state.begin(), state.end()), std::ios::binary);
    auto checkpoint = io::read_liquid_checkpoint(in, "co-simulation state");
    auto fresh = std::make_unique<LiquidCargo>(cargo_->tank(), std::move(checkpoint.state), cargo_->sph().config(),
                                               cargo_->gravity_world());
    fresh->set_time(checkpoint.time);
    // the rates too: the Verlet step's last evaluation is not at the state itself
    fresh->resume(io::read_step_memory(in, "co-simulation state", fresh->particles().size()));
    cargo_ = std::move(fresh);
}

std::unique_ptr<CargoModel> LiquidCargoModel::clone() const {
    // the constructor rebuilds the copy once more: twice the SPH set-up, once per server session
    return std::make_unique<LiquidCargoModel>(rebuilt(*cargo_));
}

std::string LiquidCargoModel::label() const {
    return fmt::format("{} SPH particles", cargo_->particles().size());
}

std::vector<CargoColumn> LiquidCargoModel::columns() const {
    return {{"max_density_deviation", "", "max_density_deviation"}, {"time_step", "s", ""}};
}

void LiquidCargoModel::sample(std::vector<double>& row) const {
    row.push_back(max_density_deviation(*cargo_));
    row.push_back(cargo_->last_time_step());
}

void LiquidCargoModel::write_frame(FrameSink& sink) const {
    const auto& cargo = *cargo_;
    const auto& p = cargo.particles();
    const auto& eos = cargo.sph().equation_of_state();
    std::vector<double> pressure(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) pressure[i] = eos.pressure(cargo.fluid().density[i]);
    const io::VtkPointScalar extra[] = {{"density", cargo.fluid().density}, {"pressure", pressure}};
    std::vector<std::uint64_t> id(p.id.begin(), p.id.end());
    // radius: half the spacing, the size of the volume a particle stands for
    const std::vector<double> radius(p.size(), 0.5 * cargo.sph().config().spacing);
    io::write_particles_vtp(sink.next_frame("particles", "frame", cargo.time()), p.x, radius, p.v, id, extra);
    if (!sph::free_surface_available()) return;
    sph::SurfaceOptions options;
    options.spacing = cargo.sph().config().spacing;
    const sph::SurfaceMesh surface = sph::extract_free_surface(p.x, options);
    io::write_mesh_vtp(sink.next_frame("surface", "surface", cargo.time()), surface.vertices, surface.triangles);
}

bool LiquidCargoModel::write_checkpoint(const std::filesystem::path& file, const std::string& fingerprint) const {
    io::write_liquid_checkpoint(file, *cargo_, fingerprint);
    return true;
}

void LiquidCargoModel::add_summary_head(io::JsonValue& o, std::size_t steps, double duration) const {
    o["cargo_model"] = "liquid";
    o["particles"] = cargo_->particles().size();
    o["boundary_particles"] = cargo_->sph().boundary().size();
    o["cargo_mass_kg"] = particles::total_mass(cargo_->particles());
    o["mean_time_step_s"] = steps > 0 ? duration / static_cast<double>(steps) : 0.0;
}

void LiquidCargoModel::add_summary_tail(io::JsonValue& o) const {
    o["stage_shares"] = stage_shares<sph::Stage>(cargo_->sph());
}

void LiquidCargoModel::describe_settled(io::JsonValue& o, const SettlingFacts& facts,
                                        const std::string& fingerprint) const {
    const auto& cargo = *cargo_;
    const auto& p = cargo.particles();
    const Vec3 cog = particles::centre_of_mass(p);
    o["cargo_model"] = "liquid";
    o["particles"] = p.size();
    o["boundary_particles"] = cargo.sph().boundary().size();
    o["mass_kg"] = particles::total_mass(p);
    o["cog_m"] = io::JsonValue::Array{cog.x(), cog.y(), cog.z()};
    io::JsonValue::Array surface;
    for (double z : cargo.fill_surface_height()) surface.push_back(z);
    o["fill_surface_height_m"] = std::move(surface);
    o["spacing_m"] = cargo.sph().config().spacing;
    add_settling_facts(o, facts);
    o["max_density_deviation"] = max_density_deviation(cargo);
    o["fingerprint"] = fingerprint;
}

}  // namespace cargodyn::cargo
