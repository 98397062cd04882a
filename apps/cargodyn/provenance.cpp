#include "provenance.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/scenario/write_scenario.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <fstream>
#include <vector>

namespace cargodyn::app {

namespace {
std::string host_name() {
    char name[256] = {};
    return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}

/// The scenario file and every file it names, in the order of its tables.
std::vector<std::filesystem::path> named_files(const scenario::Scenario& s) {
    std::vector<std::filesystem::path> files;
    if (!s.overridden) files.push_back(s.file);
    if (s.has_cargo && s.tank.shape == scenario::TankShape::stl) files.push_back(s.tank.mesh);
    if (s.has_cargo && s.cargo.checkpoint) files.push_back(*s.cargo.checkpoint);
    if (s.motion && s.motion->kind == scenario::MotionKind::table) files.push_back(s.motion->table);
    if (s.vehicle) {
        files.push_back(s.vehicle->vehicle_file);
        if (s.vehicle->mjcf) files.push_back(*s.vehicle->mjcf);
    }
    return files;
}
}  // namespace

std::string version_line() { return fmt::format("cargodyn {} (commit {})", version(), commit()); }

std::uint64_t file_hash(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw IoError(fmt::format("{}: cannot be read to record its hash in the provenance", file.string()));
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis and prime (64 bit)
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        for (std::streamsize k = 0; k < in.gcount(); ++k) {
            h ^= static_cast<unsigned char>(buffer[k]);
            h *= 1099511628211ull;
        }
    }
    return h;
}

io::JsonValue provenance(const scenario::Scenario& s) {
    io::JsonValue o = io::JsonValue::object();
    o["version"] = version();
    o["commit"] = commit();
    o["host"] = host_name();
    o["threads"] = s.run.threads;
    io::JsonValue files = io::JsonValue::object();
    for (const auto& f : named_files(s))
        files[std::filesystem::absolute(f).string()] = fmt::format("{:016x}", file_hash(f));
    o["files"] = std::move(files);
    // a changed scenario is recorded as the text that ran (scenario.resolved.toml)
    if (s.overridden) o["overridden_from"] = std::filesystem::absolute(s.file).string();
    return o;
}

std::string provenance_json(const scenario::Scenario& s) { return provenance(s).dump(-1); }

void write_resolved_scenario(const scenario::Scenario& s, const std::filesystem::path& dir) {
    const auto file = dir / "scenario.resolved.toml";
    std::ofstream out(file);
    out << scenario::write_scenario(s);
    if (!out) throw IoError(fmt::format("{}: write failed", file.string()));
}

}  // namespace cargodyn::app
