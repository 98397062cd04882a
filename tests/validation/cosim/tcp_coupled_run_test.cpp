// A coupled run through TCP gives the in-process run bit for bit: the truck brakes at load case 3
// with a small granular cargo served by a CargoServer on an ephemeral loopback port (its factory
// builds the cargo::GranularCargoModel from the same settled state) and reached through TcpCargoClient.
// Reference: the same run with the cargo::GranularCargoModel in process.
// Tolerance: none. The protocol carries doubles as their IEEE bits (docs/cosim-protocol.md) and
// both cargo models take the same steps on one thread each, so every exchanged wrench and every
// truck sample must have identical bits.

#include "cargodyn/cosim/tcp_client.hpp"
#include "cargodyn/cosim/tcp_server.hpp"

#include <gtest/gtest.h>

#include "unit/cosim/tcp_peers.hpp"
#include "support/measured.hpp"
#include "validation/cosim/cosim_scene.hpp"
#include <bit>
#include <cstdint>
#include <omp.h>

namespace cargodyn {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) {
    for (int k = 0; k < 3; ++k)
        if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
    return true;
}

bool same_bits(const Wrench& a, const Wrench& b) {
    return same_bits(a.force, b.force) && same_bits(a.torque, b.torque);
}

TEST(CoupledRun, OverTcpEqualsInProcessBitForBit) {
    cosim::testing::Watchdog watchdog(std::chrono::seconds(60));
    omp_set_num_threads(1);  // the server's model runs on one thread too (see the factory)
    const cargo::ParticleCargo settled = test::make_granular_cargo({});
    const auto make_model = [&settled] {
        omp_set_num_threads(1);  // per thread: the server calls this on its own thread
        return std::make_unique<cargo::GranularCargoModel>(
            std::make_unique<cargo::ParticleCargo>(settled));
    };
    const vehicle::TruckParameters truck = test::truck_18t();
    const vehicle::ManoeuvreConfig braking = test::short_braking(0.6, 0.1, 3);
    const cosim::CouplerConfig config;

    auto local = make_model();
    const test::CoupledRun in_process = test::run_coupled(truck, *local, config, braking);

    cosim::ServerOptions server_options;
    server_options.quiet = true;
    cosim::testing::ServerThread server(
        server_options, [&] { return std::unique_ptr<cargo::CargoModel>(make_model()); });
    cosim::ClientOptions client_options;
    client_options.port = server.port();
    client_options.exchange_interval = config.exchange_interval;
    client_options.reply_timeout = 10.0;
    cosim::TcpCargoClient remote(client_options);
    EXPECT_EQ(remote.properties().particles, local->properties().particles);
    const test::CoupledRun over_tcp = test::run_coupled(truck, remote, config, braking);
    remote.close();

    ASSERT_EQ(over_tcp.exchanges.size(), in_process.exchanges.size());
    ASSERT_GT(in_process.exchanges.size(), 500u);
    for (std::size_t k = 0; k < in_process.exchanges.size(); ++k) {
        ASSERT_TRUE(same_bits(over_tcp.exchanges[k].cargo, in_process.exchanges[k].cargo))
            << "interval " << k << ": in process "
            << in_process.exchanges[k].cargo.force.transpose() << ", over TCP "
            << over_tcp.exchanges[k].cargo.force.transpose();
        ASSERT_TRUE(same_bits(over_tcp.exchanges[k].motion.position,
                              in_process.exchanges[k].motion.position))
            << "interval " << k;
    }
    ASSERT_EQ(over_tcp.result.samples.size(), in_process.result.samples.size());
    for (std::size_t k = 0; k < in_process.result.samples.size(); ++k) {
        const vehicle::Sample& a = in_process.result.samples[k];
        const vehicle::Sample& b = over_tcp.result.samples[k];
        ASSERT_TRUE(same_bits(a.velocity, b.velocity) && same_bits(a.cardan, b.cardan))
            << "sample at t = " << a.time;
    }
    // the series compared are not those of a cargo at rest: the surge loaded the tank
    double largest_x = 0.0;
    for (const auto& r : in_process.exchanges)
        largest_x = std::max(largest_x, std::abs(r.cargo.force.x()));
    EXPECT_GT(largest_x, 0.3 * local->properties().mass * standard_gravity);
    test::record_measuredf("identical (%zu exchanges; largest F_x %.2g M g)",
                           in_process.exchanges.size(),
                           largest_x / (local->properties().mass * standard_gravity));
}

}  // namespace
}  // namespace cargodyn
