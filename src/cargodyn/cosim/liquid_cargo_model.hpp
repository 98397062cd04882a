// The liquid (SPH) cargo behind the co-simulation interface: advances the liquid over an exchange
// interval under the interpolated tank motion, the SPH step adapting inside it and landing on
// its end exactly, and returns the mean wall wrench (docs/models/sph.md, "Coupling").
#pragma once

#include "cargodyn/cargo/liquid_cargo.hpp"
#include "cargodyn/cosim/cargo_model.hpp"

#include <memory>

namespace cargodyn::cosim {

class LiquidCargoModel final : public CargoModel {
public:
    explicit LiquidCargoModel(std::unique_ptr<cargo::LiquidCargo> cargo);

    /// Mass, centre of mass and inertia of the liquid as point masses [tank frame].
    CargoProperties properties() const override;
    /// Mean wrench over the interval: sum_k dt_k R(t_k+1/2) W_k / H with W_k the midpoint wall
    /// wrench of SPH step k [N, N m, world axes, about the tank reference point].
    Wrench advance(const TankMotionInterval& interval) override;
    /// The liquid checkpoint (io/liquid_checkpoint.hpp) of the current state.
    std::vector<std::uint8_t> save_state() const override;
    /// Rebuilds the cargo from a saved state of the same tank and liquid.
    void restore_state(std::span<const std::uint8_t> state) override;
    double time() const override { return cargo_->time(); }

    const cargo::LiquidCargo& cargo() const { return *cargo_; }
    /// An independent copy in the same state (a fresh model per server session).
    std::unique_ptr<LiquidCargoModel> clone() const;

private:
    std::unique_ptr<cargo::LiquidCargo> cargo_;
};

}  // namespace cargodyn::cosim
