// A coupled run: the truck with its cargo through the co-simulation coupler (docs/cosim.md), the
// cargo in process or behind `cargodyn serve`; and the serve command itself.
#include "coupled_run.hpp"

#include "cargo_run.hpp"
#include "provenance.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/core/progress.hpp"
#include "cargodyn/cosim/coupler.hpp"
#include "cargodyn/cosim/fmu_cargo_client.hpp"
#include "cargodyn/cosim/tcp_client.hpp"
#include "cargodyn/cosim/tcp_server.hpp"
#include "cargodyn/io/csv_writer.hpp"
#include "cargodyn/io/json_writer.hpp"
#include "cargodyn/scenario/coupling_config.hpp"
#include "cargodyn/scenario/vehicle_run.hpp"
#include "cargodyn/vehicle/manoeuvre.hpp"

#include <fmt/core.h>

#include <chrono>
#include <optional>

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

/// The cargo side of a coupled run: the scenario's cargo model here (make_cargo_model), with
/// transport = "tcp" the client to the `cargodyn serve` that runs it, whatever its kind, or with
/// transport = "fmu" an instance of the cargo FMU (`cargodyn fmu`).
std::unique_ptr<cargo::CargoModel> open_cargo_side(const scenario::Scenario& s, const scenario::CouplingConfig& coupling,
                                                   io::RunDirectory& dir, bool quiet) {
    if (coupling.transport == scenario::Transport::tcp) {
        cosim::ClientOptions o;
        o.host = coupling.host;
        o.port = static_cast<std::uint16_t>(coupling.port);
        o.token = coupling.token;
        o.exchange_interval = coupling.exchange_interval;
        o.reply_timeout = coupling.timeout;
        if (!quiet) fmt::print("connecting to the cargo server at {}:{}\n", o.host, o.port);
        return std::make_unique<cosim::TcpCargoClient>(o);
    }
    if (coupling.transport == scenario::Transport::fmu) {
        cosim::FmuClientOptions o;
        o.fmu = coupling.fmu;
        o.exchange_interval = coupling.exchange_interval;
        o.threads = s.run.threads;
        if (!quiet) fmt::print("loading the cargo FMU {}\n", o.fmu.string());
        return std::make_unique<cosim::FmuCargoClient>(o);
    }
    auto settled = setup::make_settled_cargo(s, quiet);
    write_settled_state(s, settled, dir);
    return setup::make_cargo_model(s, std::move(settled));
}

const char* model_name(scenario::CargoModelKind kind) {
    switch (kind) {
        case scenario::CargoModelKind::granular: return "granular";
        case scenario::CargoModelKind::liquid: return "liquid";
        case scenario::CargoModelKind::rigid: return "rigid";
        case scenario::CargoModelKind::reduced: return "reduced";
    }
    return "?";
}

void write_cosim_json(const CoupledReport& report, const cargo::CargoProperties& properties,
                      scenario::CargoModelKind model, const scenario::CouplingConfig& coupling, double simulated,
                      const std::filesystem::path& file) {
    io::JsonValue o = io::JsonValue::object();
    o["cargo_model"] = model_name(model);
    o["transport"] = scenario::transport_keyword(coupling.transport);
    o["particles"] = properties.particles;
    o["cargo_mass_kg"] = properties.mass;
    const Vec3& c = properties.centre_of_gravity;
    o["cargo_cog_tank_m"] = io::JsonValue::array({c.x(), c.y(), c.z()});
    o["exchange_interval_s"] = coupling.exchange_interval;
    o["rigid_split"] = coupling.rigid_split;
    o["intervals"] = report.intervals;
    o["wall_time_s"] = report.wall_seconds;
    o["cargo_time_s"] = report.cargo_seconds;
    o["coupling_time_s"] = report.coupling_seconds;
    o["vehicle_and_output_time_s"] = report.wall_seconds - report.cargo_seconds - report.coupling_seconds;
    o["simulated_time_s"] = simulated;
    io::write_json_file(file, o);
}

}  // namespace

CoupledReport run_coupled(const scenario::Scenario& s, io::RunDirectory& dir, bool quiet) {
    const auto start = std::chrono::steady_clock::now();
    auto vehicle = *s.vehicle;  // a copy: it will carry the cargo's rigid twin
    const auto& coupling = *s.coupling;
    const auto cargo = open_cargo_side(s, coupling, dir, quiet);

    // the vehicle carries the settled cargo's rigid twin: same mass, centre and inertia
    const auto properties = cargo->properties();
    vehicle.truck.tank.cargo = cosim::equivalent_rigid_body(properties, vehicle.truck.tank.reference_point);
    if (!coupling.rigid_split) {
        // a cargo body of negligible mass and inertia; the whole cargo wrench goes across.
        // Known limit: the suspension's design position is then that of an empty truck.
        auto& body = vehicle.truck.tank.cargo;
        body.mass *= 1e-6, body.inertia *= 1e-6, body.products *= 1e-6;
        if (!quiet && properties.mass > 0.5 * (vehicle::total_mass(vehicle.truck) - body.mass))
            fmt::print(stderr,
                       "cargodyn: warning: [coupling] rigid_split = false with a cargo of {:.0f} kg: the "
                       "explicit exchange of the whole wrench diverges on this truck above about half "
                       "its empty mass (docs/cosim.md)\n",
                       properties.mass);
    }

    cosim::CouplerConfig config;
    config.exchange_interval = coupling.exchange_interval;
    config.rigid_split = coupling.rigid_split;
    cosim::Coupler coupler(*cargo, config, properties);
    FrameClock frames(dir, s.output.frames_per_second);
    Progress progress("coupled run, " + cargo->label(), vehicle.manoeuvre.time_limit, quiet);
    vehicle::Truck truck(vehicle.truck);
    coupler.hold_initial_wrench(truck);  // loaded through the steady run before t = 0
    vehicle::Manoeuvre manoeuvre(truck, vehicle.manoeuvre, vehicle.driver);
    // the manoeuvre as a loop over exchange intervals; frames and progress observe it
    frames.maybe_write(*cargo);
    while (coupler.advance_interval(truck, manoeuvre)) {
        frames.maybe_write(*cargo);
        progress.update(truck.time());
    }
    const auto result = manoeuvre.finish(truck);
    progress.finish();
    cargo->finish();
    write_exchanges(coupler.records(), dir.path("cargo_wrench.csv"), vehicle.csv_precision);
    CoupledReport report;
    report.cargo_seconds = coupler.cargo_seconds();
    report.coupling_seconds = coupler.coupling_seconds();
    report.intervals = coupler.intervals();
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    scenario::write_vehicle_timeseries(result, dir.path("timeseries.csv"), vehicle.csv_precision);
    scenario::write_vehicle_summary(vehicle, result, dir.path("summary.json"), provenance_json(s));
    write_cosim_json(report, properties, s.cargo.model, coupling, result.summary.duration, dir.path("cosim.json"));
    if (vehicle.figures) scenario::plot_vehicle_figures(dir.temporary(), quiet);
    return report;
}

void serve_cargo(const scenario::Scenario& s, const ServeOptions& options) {
    const auto coupling = s.coupling.value_or(scenario::CouplingConfig{});
    const auto settled = setup::make_cargo_model(s, setup::make_settled_cargo(s, options.quiet));
    cosim::ServerOptions o;
    o.address = options.address;
    o.port = static_cast<std::uint16_t>(options.port);
    o.token = options.token.empty() ? coupling.token : options.token;
    o.exchange_interval = options.accept_client_interval ? 0.0 : coupling.exchange_interval;
    o.max_sessions = options.max_sessions;
    o.quiet = options.quiet;
    // 0 for a cargo that steps adaptively (liquid) or not at all (rigid)
    o.cargo_time_step = settled->fixed_time_step();
    // every session starts from the settled state, whatever the previous one did
    cosim::serve(o, [&] { return settled->clone(); });
}

}  // namespace cargodyn::app
