// The granular cargo (DEM) behind the one cargo interface: advances the particles under the
// tank motion and returns the mean wall wrench; offers the overlap and contact columns,
// particle frames, the granular checkpoint and the DEM stage shares.
#pragma once

#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/cargo/particle_model_base.hpp"

#include <memory>

namespace cargodyn::cargo {

class GranularCargoModel final : public ParticleModelBase<ParticleCargo> {
public:
    explicit GranularCargoModel(std::unique_ptr<ParticleCargo> cargo);

    CargoProperties properties() const override { return properties_of(cargo_->particles()); }
    /// The granular checkpoint (io/checkpoint.hpp) of the current state.
    std::vector<std::uint8_t> save_state() const override;
    void restore_state(std::span<const std::uint8_t> state) override;
    std::unique_ptr<CargoModel> clone() const override;
    double fixed_time_step() const override { return cargo_->time_step(); }

    std::string kind() const override { return "granular"; }
    std::string label() const override;
    /// max_overlap [m] (its peak as max_overlap_m) and contacts.
    std::vector<CargoColumn> columns() const override;
    void sample(std::vector<double>& row) const override;
    /// particles/frame_NNNNN.vtp: position, radius, velocity, id.
    void write_frame(FrameSink& sink) const override;
    bool write_checkpoint(const std::filesystem::path& file, const std::string& fingerprint) const override;
    void add_summary_head(io::JsonValue& summary, std::size_t steps, double duration) const override;
    void add_summary_tail(io::JsonValue& summary) const override;
    void describe_settled(io::JsonValue& settle, const SettlingFacts& facts,
                          const std::string& fingerprint) const override;
};

}  // namespace cargodyn::cargo
