// The granular particle cargo behind the co-simulation interface: advances the DEM cargo over an
// exchange interval under the interpolated tank motion and returns the mean wall wrench.
#pragma once

#include "cargodyn/cargo/particle_cargo.hpp"
#include "cargodyn/cosim/cargo_model.hpp"

#include <memory>

namespace cargodyn::cosim {

/// Mass properties of a particle set (spheres as solid bodies) in the tank frame.
CargoProperties properties_of(const particles::ParticleSet& set);

class ParticleCargoModel final : public CargoModel {
public:
    explicit ParticleCargoModel(std::unique_ptr<cargo::ParticleCargo> cargo);

    CargoProperties properties() const override;
    Wrench advance(const TankMotionInterval& interval) override;
    std::vector<std::uint8_t> save_state() const override;
    void restore_state(std::span<const std::uint8_t> state) override;
    double time() const override { return cargo_->time(); }

    const cargo::ParticleCargo& cargo() const { return *cargo_; }
    /// An independent copy in the same state (a fresh model per server session).
    std::unique_ptr<ParticleCargoModel> clone() const;

private:
    std::unique_ptr<cargo::ParticleCargo> cargo_;
};

}  // namespace cargodyn::cosim
