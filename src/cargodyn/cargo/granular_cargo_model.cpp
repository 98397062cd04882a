#include "cargodyn/cargo/granular_cargo_model.hpp"

#include "cargodyn/cargo/packing.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/io/checkpoint.hpp"
#include "cargodyn/io/vtk_writer.hpp"

#include <fmt/core.h>

#include <sstream>

namespace cargodyn::cargo {

GranularCargoModel::GranularCargoModel(std::unique_ptr<ParticleCargo> cargo) {
    if (!cargo) throw SimulationError("GranularCargoModel needs a cargo");
    cargo_ = std::move(cargo);
}

std::vector<std::uint8_t> GranularCargoModel::save_state() const {
    std::ostringstream out(std::ios::binary);
    io::write_checkpoint(out, *cargo_, "co-simulation state");
    const std::string bytes = out.str();
    return {bytes.begin(), bytes.end()};
}

void GranularCargoModel::restore_state(std::span<const std::uint8_t> state) {
    std::istringstream in(std::string(state.begin(), state.end()), std::ios::binary);
    auto checkpoint = io::read_checkpoint(in, "co-simulation state");
    auto set = checkpoint.particles;
    auto fresh = std::make_unique<ParticleCargo>(cargo_->tank(), std::move(set), cargo_->dem().config(),
                                                 cargo_->time_step(), cargo_->gravity_world());
    io::restore_checkpoint(*fresh, std::move(checkpoint));
    cargo_ = std::move(fresh);
}

std::unique_ptr<CargoModel> GranularCargoModel::clone() const {
    auto copy = std::make_unique<GranularCargoModel>(std::make_unique<ParticleCargo>(
        cargo_->tank(), cargo_->particles(), cargo_->dem().config(), cargo_->time_step(),
        cargo_->gravity_world()));
    copy->restore_state(save_state());
    return copy;
}

std::string GranularCargoModel::label() const {
    return fmt::format("{} particles", cargo_->particles().size());
}

std::vector<CargoColumn> GranularCargoModel::columns() const {
    return {{"max_overlap", "m", "max_overlap_m"}, {"contacts", "", ""}};
}

void GranularCargoModel::sample(std::vector<double>& row) const {
    row.push_back(cargo_->dem().max_overlap());
    row.push_back(static_cast<double>(cargo_->dem().contact_count()));
}

void GranularCargoModel::write_frame(FrameSink& sink) const {
    const auto& p = cargo_->particles();
    std::vector<std::uint64_t> id(p.id.begin(), p.id.end());
    io::write_particles_vtp(sink.next_frame("particles", "frame", cargo_->time()), p.x, p.radius, p.v, id);
}

bool GranularCargoModel::write_checkpoint(const std::filesystem::path& file, const std::string& fingerprint) const {
    io::write_checkpoint(file, *cargo_, fingerprint);
    return true;
}

void GranularCargoModel::add_summary_head(io::JsonValue& o, std::size_t, double) const {
    o["particles"] = cargo_->particles().size();
    o["cargo_mass_kg"] = particles::total_mass(cargo_->particles());
    o["time_step_s"] = cargo_->time_step();
}

void GranularCargoModel::add_summary_tail(io::JsonValue& o) const {
    o["stage_shares"] = stage_shares<dem::Stage>(cargo_->dem());
}

void GranularCargoModel::describe_settled(io::JsonValue& o, const SettlingFacts& facts,
                                          const std::string& fingerprint) const {
    const auto& p = cargo_->particles();
    const Vec3 cog = particles::centre_of_mass(p);
    const Mat3 inertia = particles::inertia_tensor(p, cog);
    o["particles"] = p.size();
    o["mass_kg"] = particles::total_mass(p);
    o["cog_m"] = io::JsonValue::Array{cog.x(), cog.y(), cog.z()};
    io::JsonValue::Array rows;
    for (int r = 0; r < 3; ++r) rows.push_back(io::JsonValue::Array{inertia(r, 0), inertia(r, 1), inertia(r, 2)});
    o["inertia_about_cog_kg_m2"] = std::move(rows);
    o["time_step_s"] = cargo_->time_step();
    add_settling_facts(o, facts);
    o["max_overlap_m"] = cargo_->dem().max_overlap();
    // the packing decides how the bed surges (docs/models/packing.md)
    const PackingMeasure packing = measure_packing(cargo_->tank(), p);
    o["solid_fraction"] = packing.samples > 0 ? io::JsonValue(packing.solid_fraction) : io::JsonValue(nullptr);
    o["solid_fraction_sampled_volume_m3"] = packing.sampled_volume;
    o["fingerprint"] = fingerprint;
}

}  // namespace cargodyn::cargo
