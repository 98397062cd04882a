// What the granular and the liquid cargo model share: a particle engine (ParticleCargo or
// LiquidCargo, the same verbs) owned behind the cargo interface, and the parts of the interface
// that only read it or advance it.
#pragma once

#include "cargodyn/cargo/cargo_model.hpp"

#include <memory>

namespace cargodyn::cargo {

template <class Engine>
class ParticleModelBase : public CargoModel {
public:
    double time() const override { return cargo_->time(); }
    /// The engine's mean wall wrench over the span, in tank and world axes.
    CargoWrench advance_to(double t_end, const MotionFunction& motion) override {
        CargoWrench w;
        w.tank = cargo_->advance(t_end, motion, 0.0, &w.world);
        return w;
    }
    std::size_t steps_taken() const override { return cargo_->steps_taken(); }
    double kinetic_energy() const override { return particles::kinetic_energy(cargo_->particles()); }
    Vec3 centre_of_gravity() const override { return particles::centre_of_mass(cargo_->particles()); }
    const geometry::TriangleMesh* tank() const override { return &cargo_->tank(); }

    const Engine& cargo() const { return *cargo_; }

protected:
    std::unique_ptr<Engine> cargo_;
};

}  // namespace cargodyn::cargo
