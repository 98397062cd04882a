// The liquid cargo (SPH) behind the one cargo interface: advances the liquid under the tank
// motion, the SPH step adapting inside each span and landing on its end exactly, and returns the
// mean wall wrench, sum_k dt_k W_k / H with W_k the midpoint wall wrench of SPH step k (in world
// axes each W_k turned by its step's midpoint orientation; docs/models/sph.md, "Coupling").
// Offers the density-deviation and time-step columns, particle and free-surface frames, the
// liquid checkpoint and the SPH stage shares.
#pragma once

#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/cargo/particle_model_base.hpp"

#include <memory>

namespace cargodyn::cargo {

class LiquidCargoModel final : public ParticleModelBase<LiquidCargo> {
public:
    /// Rebuilds the cargo from its state alone (see the constructor's comment).
    explicit LiquidCargoModel(std::unique_ptr<LiquidCargo> cargo);

    /// Mass, centre of mass and inertia of the liquid as point masses [tank frame].
    CargoProperties properties() const override;
    /// Also refuses an empty interval, and sets the clock to the interval's start so that the
    /// last step lands on its end bit for bit.
    Wrench advance(const TankMotionInterval& interval) override;
    /// The liquid checkpoint (io/liquid_checkpoint.hpp) of the current state.
    std::vector<std::uint8_t> save_state() const override;
    /// Rebuilds the cargo from a saved state of the same tank and liquid.
    void restore_state(std::span<const std::uint8_t> state) override;
    std::unique_ptr<CargoModel> clone() const override;

    std::string kind() const override { return "liquid"; }
    std::string label() const override;
    /// max_density_deviation (its peak under the same name) and time_step [s].
    std::vector<CargoColumn> columns() const override;
    void sample(std::vector<double>& row) const override;
    /// particles/frame_NNNNN.vtp (radius, velocity, density, pressure) and, with OpenVDB in the
    /// build, the free surface as surface/surface_NNNNN.vtp (sph/free_surface.hpp), tank frame.
    void write_frame(FrameSink& sink) const override;
    bool write_checkpoint(const std::filesystem::path& file, const std::string& fingerprint) const override;
    void add_summary_head(io::JsonValue& summary, std::size_t steps, double duration) const override;
    void add_summary_tail(io::JsonValue& summary) const override;
    void describe_settled(io::JsonValue& settle, const SettlingFacts& facts,
                          const std::string& fingerprint) const override;

};

/// max |rho / rho0 - 1| over the liquid's particles [-].
double max_density_deviation(const LiquidCargo& cargo);

}  // namespace cargodyn::cargo
