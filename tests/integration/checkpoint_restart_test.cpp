// A run restarted from a checkpoint continues exactly as the uninterrupted run (bit for bit at
// the same thread count): particles, contact histories, neighbour list and clock are restored.
#include "cargodyn/cargo/lattice_fill.hpp"
#include "cargodyn/cargo/prescribed_motion.hpp"
#include "cargodyn/core/error.hpp"
#include "cargodyn/io/checkpoint.hpp"
#include "support/dem_scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace cargodyn {
namespace {

struct Bed {
    geometry::TriangleMesh tank = geometry::make_box_tank(0.12, 0.06, 0.08, 1, 0.0);
    dem::DemConfig config = test::config_for(dem::Material{}, "hertz_mindlin");
    double dt = 5e-5;

    cargo::ParticleCargo fresh() const {
        cargo::FillSpec fill;
        fill.radius = 0.004;
        fill.fill_fraction = 0.6;
        return cargo::ParticleCargo(tank, cargo::fill_lattice(tank, fill), config, dt,
                                    Vec3(0, 0, -standard_gravity));
    }
};

std::filesystem::path temp_file(const char* name) {
    return std::filesystem::temp_directory_path() / (std::string(name) + std::to_string(::getpid()));
}

TEST(CheckpointRestart, ContinuesBitForBit) {
    const Bed bed;
    const auto shake = cargo::make_sine_motion(Vec3(0.004, 0.002, 0.0), 5.0);
    const auto motion = [&](double t) { return shake->at(t); };
    // settle briefly, shake, checkpoint mid-motion, go on
    auto uninterrupted = bed.fresh();
    cargo::SettlingParams settle;
    settle.max_time = 0.2;
    cargo::settle(uninterrupted, settle);
    uninterrupted.advance(0.05, motion);
    const auto file = temp_file("cargodyn-ckpt-");
    io::write_checkpoint(file, uninterrupted, "test");
    uninterrupted.advance(0.12, motion);

    auto checkpoint = io::read_checkpoint(file);
    EXPECT_EQ(checkpoint.fingerprint, "test");
    EXPECT_DOUBLE_EQ(checkpoint.time, 0.05);
    cargo::ParticleCargo restarted(bed.tank, checkpoint.particles, bed.config, bed.dt,
                                   Vec3(0, 0, -standard_gravity));
    io::restore_checkpoint(restarted, std::move(checkpoint));
    restarted.advance(0.12, motion);
    std::filesystem::remove(file);

    const auto& a = uninterrupted.particles();
    const auto& b = restarted.particles();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.id[i], b.id[i]) << "same order";
        ASSERT_EQ(a.x[i], b.x[i]) << "particle " << a.id[i];
        ASSERT_EQ(a.v[i], b.v[i]) << "particle " << a.id[i];
        ASSERT_EQ(a.omega[i], b.omega[i]) << "particle " << a.id[i];
    }
    EXPECT_EQ(uninterrupted.wrench().force, restarted.wrench().force);
    EXPECT_GT(uninterrupted.dem().contact_count(), a.size()) << "a bed, not a gas";
}

TEST(CheckpointRestart, WithoutContactHistoryTheRunDiffers) {
    // the oracle above must be able to fail: dropping the tangential history changes the result
    const Bed bed;
    auto run = bed.fresh();
    cargo::SettlingParams settle;
    settle.max_time = 0.2;
    cargo::settle(run, settle);
    const auto file = temp_file("cargodyn-ckpt-nohist-");
    io::write_checkpoint(file, run, "test");
    auto checkpoint = io::read_checkpoint(file);
    std::filesystem::remove(file);
    checkpoint.pair_history.clear();
    cargo::ParticleCargo restarted(bed.tank, checkpoint.particles, bed.config, bed.dt,
                                   Vec3(0, 0, -standard_gravity));
    io::restore_checkpoint(restarted, std::move(checkpoint));
    const auto rest = [](double) { return TankMotion{}; };
    run.advance(run.time() + 0.01, rest);
    restarted.advance(restarted.time() + 0.01, rest);
    bool differs = false;
    for (std::size_t i = 0; i < run.particles().size(); ++i)
        differs |= run.particles().x[i] != restarted.particles().x[i];
    EXPECT_TRUE(differs);
}

TEST(CheckpointRestart, RejectsTruncatedAndForeignFiles) {
    const Bed bed;
    auto run = bed.fresh();
    const auto file = temp_file("cargodyn-ckpt-bad-");
    io::write_checkpoint(file, run, "test");
    const auto size = std::filesystem::file_size(file);
    std::filesystem::resize_file(file, size / 2);
    EXPECT_THROW(io::read_checkpoint(file), IoError);
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out << "not a checkpoint at all";
    }
    try {
        io::read_checkpoint(file);
        FAIL() << "expected IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("not a cargodyn checkpoint"), std::string::npos);
    }
    std::filesystem::remove(file);
    EXPECT_THROW(io::read_checkpoint(file), IoError);
}

}  // namespace
}  // namespace cargodyn
