#include "coupled_run.hpp"

#include "cargo_run.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/cosim/coupler.hpp"
#include "cargodyn/cosim/particle_cargo_model.hpp"
#include "cargodyn/io/csv_writer.hpp"
#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/io/vtk_writer.hpp"
#include "cargodyn/scenario/coupling_config.hpp"
#include "cargodyn/scenario/vehicle_run.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"

#include <fmt/core.h>

#include <chrono>

namespace cargodyn::app {

namespace {

void write_exchanges(const std::vector<cosim::ExchangeRecord>& records, const std::filesystem::path& file,
                     int precision) {
    std::vector<io::CsvColumn> columns{{"time", "s"}};
    for (const char* what : {"cargo", "rigid", "applied"}) {
        for (const char* a : {"x", "y", "z"}) columns.push_back({fmt::format("{}_force_world_{}", what, a), "N"});
        for (const char* a : {"x", "y", "z"}) columns.push_back({fmt::format("{}_torque_world_{}", what, a), "N m"});
    }
    for (const char* a : {"x", "y", "z"}) columns.push_back({fmt::format("tank_acceleration_{}", a), "m/s^2"});
    io::CsvWriter csv(file, columns, precision);
    for (const auto& r : records) {
        std::vector<double> row{r.time};
        for (const Wrench* w : {&r.cargo, &r.rigid, &r.applied}) {
            row.insert(row.end(), {w->force.x(), w->force.y(), w->force.z()});
            row.insert(row.end(), {w->torque.x(), w->torque.y(), w->torque.z()});
        }
        row.insert(row.end(), {r.motion.acceleration.x(), r.motion.acceleration.y(), r.motion.acceleration.z()});
        csv.write_row(row);
    }
    csv.flush();
}

}  // namespace

CoupledReport run_coupled(const scenario::Scenario& s, io::RunDirectory& dir, bool quiet) {
    const auto start = std::chrono::steady_clock::now();
    auto vehicle = scenario::load_vehicle_scenario(s.file);
    const auto coupling = scenario::load_coupling(s.file);
    auto settled = make_settled_cargo(s, quiet);
    write_settled_state(s, settled, dir);

    // the vehicle carries the settled cargo's rigid twin: same mass, centre and inertia
    const auto properties = cosim::properties_of(settled.cargo->particles());
    vehicle.truck.tank.cargo = cosim::equivalent_rigid_body(properties, vehicle.truck.tank.reference_point);
    const bool particles = s.cargo.model == scenario::CargoModelKind::granular;
    if (particles && !coupling.rigid_split) vehicle.truck.tank.cargo.mass = 1e-6 * properties.mass;

    CoupledReport report;
    vehicle::ManoeuvreResult result;
    if (!particles) {
        result = vehicle::run_manoeuvre(vehicle.truck, vehicle.manoeuvre, vehicle.driver);
    } else {
        cosim::ParticleCargoModel model(std::move(settled.cargo));
        cosim::CouplerConfig config;
        config.exchange_interval = coupling.exchange_interval;
        config.rigid_split = coupling.rigid_split;
        cosim::Coupler coupler(model, config, properties);
        io::PvdIndex pvd(dir.path("particles.pvd"));
        const double frame_every = s.output.frames_per_second > 0 ? 1.0 / s.output.frames_per_second : 0.0;
        int frame = 0;
        Progress progress(fmt::format("coupled run, {} particles", properties.particles),
                          vehicle.manoeuvre.time_limit, quiet);
        const auto hook = [&](vehicle::Truck& truck) {
            coupler.before_vehicle_step(truck);
            const double t = model.time();
            if (frame_every > 0 && t + 1e-12 >= frame * frame_every) {
                const auto& p = model.cargo().particles();
                const std::string name = fmt::format("particles/frame_{:05d}.vtp", frame++);
                std::vector<std::uint64_t> id(p.id.begin(), p.id.end());
                io::write_particles_vtp(dir.path(name), p.x, p.radius, p.v, id);
                pvd.add(t, name);
            }
            progress.update(truck.time());
        };
        result = vehicle::run_manoeuvre(vehicle.truck, vehicle.manoeuvre, vehicle.driver, hook);
        progress.finish();
        write_exchanges(coupler.records(), dir.path("cargo_wrench.csv"), vehicle.csv_precision);
        report.cargo_seconds = coupler.cargo_seconds();
        report.coupling_seconds = coupler.coupling_seconds();
        report.intervals = coupler.intervals();
    }
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    scenario::write_vehicle_timeseries(result, dir.path("timeseries.csv"), vehicle.csv_precision);
    scenario::write_vehicle_summary(vehicle, result, dir.path("summary.json"));
    io::JsonValue o = io::JsonValue::object();
    o["cargo_model"] = particles ? "granular" : "rigid";
    o["particles"] = properties.particles;
    o["cargo_mass_kg"] = properties.mass;
    o["cargo_cog_tank_m"] = io::JsonValue::array({properties.centre_of_gravity.x(), properties.centre_of_gravity.y(),
                                                  properties.centre_of_gravity.z()});
    o["exchange_interval_s"] = coupling.exchange_interval;
    o["rigid_split"] = coupling.rigid_split;
    o["intervals"] = report.intervals;
    o["wall_time_s"] = report.wall_seconds;
    o["cargo_time_s"] = report.cargo_seconds;
    o["coupling_time_s"] = report.coupling_seconds;
    o["vehicle_and_output_time_s"] = report.wall_seconds - report.cargo_seconds - report.coupling_seconds;
    o["simulated_time_s"] = result.summary.duration;
    io::write_json_file(dir.path("cosim.json"), o);
    if (vehicle.figures) scenario::plot_vehicle_figures(dir.temporary(), quiet);
    return report;
}

}  // namespace cargodyn::app
