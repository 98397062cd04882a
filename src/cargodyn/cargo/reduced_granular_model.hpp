// The granular bed as a reduced model (docs/models/reduced_granular.md): per compartment, the
// settled bed's rigid twin plus two motions of its centre of gravity. (1) The bed slides on the
// floor as a rigid heap with Coulomb friction, within a clearance to the end walls or baffles
// and the side walls, where a stop (a spring-dashpot of a stated frequency and restitution) takes
// it. (2) The heap's free surface tilts when the apparent gravity leans beyond the angle of
// repose from the surface's normal, at a stated rate, towards the repose limit; inside the limit
// it stays as it is, so a bed shifted by a turn stays shifted (the hysteresis of
// docs/results.md's lane change). Parameters from the scenario ([cargo.reduced]) or fitted from
// DEM runs (cargodyn fit-reduced).
#pragma once

#include "cargodyn/cargo/reduced_cargo_model.hpp"
#include "cargodyn/cargo/reduced_parameters.hpp"

#include <string>
#include <vector>

namespace cargodyn::cargo {

/// The section of a compartment across the tank.
enum class HeapSection { box, circle };

/// One compartment's bed.
struct HeapCompartment {
    Vec3 centre = Vec3::Zero();  ///< settled centre of gravity [m, tank frame]
    double mass = 0.0;           ///< [kg]
    HeapSection section = HeapSection::box;
    double length = 1.0;         ///< interior length along x [m]
    double width = 1.0;          ///< box: interior width (y); circle: the diameter [m]
    double height = 1.0;         ///< box: interior height; circle: the diameter [m]
    double depth = 0.5;          ///< the settled bed's depth [m]

    bool operator==(const HeapCompartment&) const = default;
};

/// Where the centre of gravity of a bed of `c` moves when its free surface tilts by
/// `slope_along` (about y: positive gathers the bed at +x) and `slope_across` (positive towards
/// +y) [rad] from level [m, tank axes]. Box: the wedge's exact centroid, dx = tan b L^2 / (12 h),
/// dz = tan^2 b L^2 / (24 h); circle: across, the tilted segment's centroid (geometry/tilted_fill),
/// along, the box formula for the segment's mean depth.
Vec3 heap_shift(const HeapCompartment& c, double slope_along, double slope_across);

/// The steepest surface tilt a compartment's bed can take before its surface reaches the floor
/// or the roof at an end wall (box: tan b = 2 min(h, H - h) / L); a circle's is pi/2 across.
double max_heap_slope(const HeapCompartment& c, bool along);

class ReducedGranularModel final : public ReducedCargoModel {
public:
    ReducedGranularModel(const CargoProperties& twin, std::vector<HeapCompartment> compartments,
                         const HeapParameters& parameters, geometry::TriangleMesh tank,
                         Vec3 gravity_world = Vec3(0.0, 0.0, -standard_gravity));

    std::unique_ptr<CargoModel> clone() const override;
    std::string kind() const override { return "reduced granular"; }
    std::string label() const override;
    double kinetic_energy() const override;
    std::vector<CargoColumn> columns() const override;
    void sample(std::vector<double>& row) const override;

    /// The free-surface slopes of compartment `k` [rad]: along, across.
    std::pair<double, double> slopes(std::size_t k) const;
    /// The sliding displacement of compartment `k` [m, tank axes x, y].
    std::pair<double, double> slide(std::size_t k) const;

private:
    struct Bed {
        double sx = 0.0, sy = 0.0;          ///< slide [m]
        double ux = 0.0, uy = 0.0;          ///< slide velocity [m/s]
        double ax = 0.0, ay = 0.0;          ///< slide acceleration over the last sub-step [m/s^2]
        double along = 0.0, across = 0.0;   ///< surface slopes [rad]
    };
    /// The bed's displacement from its settled centre: slide and heap shift [m, tank axes].
    Vec3 displacement(std::size_t k) const;

    void step(double h, const FrameLoads& begin, const FrameLoads& end) override;
    Wrench extra_wrench(const FrameLoads& loads) const override;
    Vec3 moment_of_displacement() const override;
    std::vector<double> element_state() const override;
    void set_element_state(std::span<const double> state) override;
    void add_model_summary(io::JsonValue& reduced) const override;

    std::vector<HeapCompartment> compartments_;
    HeapParameters parameters_;
    std::vector<Bed> beds_;
    double stop_omega_;  ///< [rad/s]
    double repose_;      ///< [rad]
    double shift_rate_;  ///< [rad/s]
};

}  // namespace cargodyn::cargo
