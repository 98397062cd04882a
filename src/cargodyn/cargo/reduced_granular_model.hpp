// The granular bed as a reduced model (docs/models/reduced_cargo.md, section "Granular"): per
// compartment, the settled bed's rigid twin plus two motions of its centre of gravity, each with
// its own inertia, so that the wall force lags a sudden push and overshoots when the motion stops,
// as a bed's does.
//  (1) The bed slides on the floor as a rigid heap with Coulomb friction, within a clearance to
//      the end walls or baffles and the side walls, where a stop (a spring-dashpot of a stated
//      frequency and restitution) takes it.
//  (2) The heap flows: where the apparent gravity leans past the angle of repose from the normal
//      of the free surface, the surface layer slides down it like a block on an incline, and the
//      bed's centre moves with the surface's tilt (the tilted section's centroid). Inside the
//      repose it stays where it is, so a bed shifted by a turn stays shifted (the hysteresis of
//      docs/results.md's lane change).
// Parameters from the scenario ([cargo.reduced]) or fitted to DEM runs (cargodyn fit-reduced).
#pragma once

#include "cargodyn/cargo/reduced_cargo_model.hpp"
#include "cargodyn/cargo/reduced_parameters.hpp"

#include <string>
#include <utility>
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
    /// The free surface's height above the settled centre [m]: where the flowing layer is, and
    /// so where the inertia of the heap's flow acts on the tank (box: depth / 2).
    double surface_height = 0.25;

    bool operator==(const HeapCompartment&) const = default;
};

/// Where the centre of gravity of a bed of `c` moves when its free surface tilts by
/// `slope_along` (about y: positive gathers the bed at +x) and `slope_across` (positive towards
/// +y) [rad] from level [m, tank axes]. Box: the wedge's exact centroid, dx = tan b L^2 / (12 h),
/// dz = tan^2 b L^2 / (24 h); circle: across, the tilted segment's centroid (geometry/tilted_fill),
/// along, the box formula for the segment's mean depth.
Vec3 heap_shift(const HeapCompartment& c, double slope_along, double slope_across);

/// The steepest surface tilt a compartment's bed can take before its surface reaches the floor
/// or the roof at an end wall (box: tan b = 2 min(h, H - h) / L); a circle's across is 1.2 rad.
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
    /// The heap's shift along one axis against its surface slope, tabulated from heap_shift
    /// (monotone), for the slope of a shift and the rise of the centre with it.
    struct ShiftTable {
        std::vector<double> slope, shift, rise;  ///< [rad], [m], [m]
        double slope_of(double s) const;
        double rise_of(double s) const;
        double max_shift() const { return shift.back(); }
    };
    /// One axis of one bed: the slide on the floor and the heap's flow.
    struct Axis {
        double slide = 0.0, slide_velocity = 0.0;  ///< [m], [m/s]
        double heap = 0.0, heap_velocity = 0.0;    ///< the heap's shift of the centre [m], [m/s]
        double slide_acceleration = 0.0;           ///< over the last sub-step [m/s^2]
        double heap_acceleration = 0.0;            ///< of the centre by the heap's flow [m/s^2]
    };
    struct Bed {
        Axis x, y;
    };
    /// The bed's displacement from its settled centre: slide and heap [m, tank axes].
    Vec3 displacement(std::size_t k) const;
    /// Advance one axis by h under the specific force's component `drive` along it and `normal`
    /// (the floor's, > 0) [m/s^2].
    void step_axis(Axis& a, const ShiftTable& table, double drive, double normal, double clearance,
                   double repose, double h) const;

    void step(double h, const FrameLoads& begin, const FrameLoads& end) override;
    Wrench extra_wrench(const FrameLoads& loads) const override;
    Vec3 moment_of_displacement() const override;
    std::vector<double> element_state() const override;
    void set_element_state(std::span<const double> state) override;
    void add_model_summary(io::JsonValue& reduced) const override;

    std::vector<HeapCompartment> compartments_;
    HeapParameters parameters_;
    std::vector<Bed> beds_;
    std::vector<std::pair<ShiftTable, ShiftTable>> tables_;  ///< along, across, per compartment
    double stop_omega_;       ///< [rad/s]
    double stop_zeta_;        ///< the stop's damping ratio, from the restitution [-]
    double repose_along_;     ///< [rad]
    double repose_across_;    ///< [rad]
};

}  // namespace cargodyn::cargo
