// A coupled run: the truck (MuJoCo) driving a settled particle cargo through the co-simulation
// coupler, or the truck carrying the cargo's equivalent rigid body (cargo model "rigid").
#pragma once

#include "cargodyn/setup/cargo_setup.hpp"
#include "cargodyn/io/run_directory.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace cargodyn::app {

struct CoupledReport {
    double wall_seconds = 0.0;
    double cargo_seconds = 0.0;
    double coupling_seconds = 0.0;
    std::size_t intervals = 0;
};

/// Run the scenario's manoeuvre with its cargo: particles in process, through a TCP cargo server
/// ([coupling] transport = "tcp"), or the rigid twin alone (cargo model "rigid").
CoupledReport run_coupled(const scenario::Scenario& s, io::RunDirectory& dir, bool quiet);

/// `cargodyn serve`: how to listen.
struct ServeOptions {
    std::string address = "127.0.0.1";
    int port = 0;
    std::string token;                    ///< else [coupling] token
    std::uint64_t max_sessions = 0;       ///< 0: until SIGINT/SIGTERM
    bool accept_client_interval = false;  ///< else insist on [coupling] exchange_interval
    bool quiet = false;
};

/// Settle the scenario's cargo (or take it from the cache) and serve it over TCP, a fresh copy of
/// the settled state per session, until SIGINT or SIGTERM.
void serve_cargo(const scenario::Scenario& s, const ServeOptions& options);

}  // namespace cargodyn::app
