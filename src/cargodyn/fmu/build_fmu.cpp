#include "cargodyn/fmu/build_fmu.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/fmi/archive.hpp"
#include "cargodyn/fmi/importer.hpp"
#include "cargodyn/fmu/cargo_fmu.hpp"
#include "cargodyn/fmu/model_description.hpp"
#include "cargodyn/scenario/coupling_config.hpp"
#include "cargodyn/scenario/write_scenario.hpp"
#include "cargodyn/setup/cargo_setup.hpp"

#include <fmt/chrono.h>
#include <fmt/core.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>

namespace cargodyn::fmu {
namespace fs = std::filesystem;

namespace {

/// "{xxxxxxxx-xxxx-4xxx-yxxx-xxxxxxxxxxxx}": a random (version 4) UUID, new for every FMU built.
std::string new_token() {
    std::random_device device;
    std::mt19937_64 random((static_cast<std::uint64_t>(device()) << 32) ^ device() ^
                           static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::uint64_t hi = random(), lo = random();
    hi = (hi & ~0xF000ULL) | 0x4000ULL;              // version 4
    lo = (lo & ~(0xC000ULL << 48)) | (0x8000ULL << 48);  // variant 10
    return fmt::format("{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}", hi >> 32, (hi >> 16) & 0xFFFF, hi & 0xFFFF, lo >> 48,
                       lo & 0xFFFFFFFFFFFFULL);
}

void write_text(const fs::path& file, const std::string& text) {
    std::ofstream out(file);
    out << text;
    if (!out) throw IoError(fmt::format("cannot write {}", file.string()));
}

/// The scenario an instance reads: the cargo's tables only, its files beside it in resources/.
scenario::Scenario resource_scenario(const scenario::Scenario& s, const fs::path& resources) {
    scenario::Scenario r = s;
    r.cargo.checkpoint = resources / "settled.ckpt";
    if (s.tank.shape == scenario::TankShape::stl) {
        fs::copy_file(s.tank.mesh, resources / "tank.stl");
        r.tank.mesh = resources / "tank.stl";
    }
    if (s.cargo.reduced.parameters) {  // a fitted reduced model travels with the FMU
        fs::copy_file(*s.cargo.reduced.parameters, resources / "reduced.toml");
        r.cargo.reduced.parameters = resources / "reduced.toml";
    }
    r.motion.reset();
    r.vehicle.reset();
    r.has_vehicle = false;
    r.vehicle_tables.clear();
    scenario::CouplingConfig coupling;  // in process inside the FMU; no token, no host
    coupling.exchange_interval = s.coupling.value_or(scenario::CouplingConfig{}).exchange_interval;
    r.coupling = coupling;
    return r;
}

/// The C library's own objects, which every Linux has and which must come from the host.
bool part_of_glibc(const std::string& name) {
    for (const char* prefix : {"linux-vdso", "ld-linux", "libc.so", "libm.so", "libdl.so", "libpthread.so",
                               "librt.so", "libutil.so", "libresolv.so", "libmvec.so"})
        if (name.rfind(prefix, 0) == 0) return true;
    return false;
}

/// Copy every shared library `binary` needs, directly or not (as the dynamic loader resolves
/// them here, `ldd`), except glibc's, into `folder`; returns their names.
std::vector<std::string> bundle_libraries(const fs::path& binary, const fs::path& folder) {
    const std::string command = "ldd '" + binary.string() + "' 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) throw IoError(fmt::format("cannot run ldd on {}", binary.string()));
    std::string output;
    char line[1024];
    while (std::fgets(line, sizeof line, pipe)) output += line;
    if (pclose(pipe) != 0) throw IoError(fmt::format("ldd {} failed:\n{}", binary.string(), output));
    std::vector<std::string> bundled;
    std::istringstream lines(output);
    for (std::string l; std::getline(lines, l);) {
        // "\tlibfmt.so.9 => /lib/x86_64-linux-gnu/libfmt.so.9 (0x...)"
        std::istringstream fields(l);
        std::string name, arrow, path;
        fields >> name >> arrow >> path;
        if (arrow != "=>" || part_of_glibc(name)) continue;
        if (path == "not") throw IoError(fmt::format("{} needs {}, which is not found here", binary.string(), name));
        fs::copy_file(fs::canonical(path), folder / name, fs::copy_options::overwrite_existing);
        bundled.push_back(name);
    }
    return bundled;
}

}  // namespace

FmuBuildReport build_fmu(const scenario::Scenario& s, const FmuBuildOptions& o) {
    if (!s.has_cargo)
        throw ScenarioError(fmt::format("{}: no [tank] and [cargo]: there is no cargo to put in an FMU", s.file.string()));
    if (o.fmi_version != 2 && o.fmi_version != 3)
        throw ScenarioError(fmt::format("--fmi {}: expected 3 (FMI 3.0) or 2 (FMI 2.0)", o.fmi_version));
    if (!fs::is_regular_file(o.binary))
        throw IoError(fmt::format("the FMU binary {} is missing (it is built with cargodyn; set CARGODYN_FMU_BINARY_DIR "
                                  "to the folder that holds it)",
                                  o.binary.string()));

    auto settled = setup::make_settled_cargo(s, o.quiet);
    fmi::TemporaryFolder staging("cargodyn-fmu-build-");
    const fs::path resources = staging.path() / "resources";
    fs::create_directories(resources);
    if (!settled.model->write_checkpoint(resources / "settled.ckpt", setup::fingerprint(s)))
        throw IoError(fmt::format("{}: the settled {} cargo has no checkpoint to put in the FMU", s.file.string(),
                                  settled.model->kind()));
    write_text(resources / scenario_resource, scenario::write_scenario(resource_scenario(s, resources), resources));
    FmuBuildReport report;
    report.token = new_token();
    write_text(resources / token_resource, report.token + "\n");

    // load the resources as an instance will: what does not load is not packed
    const CargoFmu probe("cargodyn fmu", resources.string(), report.token, nullptr);
    const auto model = setup::make_cargo_model(s, std::move(settled));
    const auto p = model->properties();
    report.cargo_kind = model->kind();
    report.particles = p.particles;
    report.mass = p.mass;
    report.exchange_interval = probe.exchange_interval();

    FmuDescription d;
    d.fmi_version = o.fmi_version;
    d.model_name = s.run.name;
    d.description = fmt::format("{} cargo of {:.1f} kg ({} particles) in its tank, from {}", report.cargo_kind,
                                p.mass, p.particles, s.file.filename().string());
    d.token = report.token;
    d.exchange_interval = report.exchange_interval;
    d.generation_tool = o.generation_tool;
    d.generated_at = fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr)));
    write_text(staging.path() / "modelDescription.xml", model_description_xml(d));

    const fs::path binaries = staging.path() / "binaries" / fmi::platform_folder(o.fmi_version);
    fs::create_directories(binaries);
    fs::copy_file(o.binary, binaries / (std::string(model_identifier) + ".so"));
    if (o.bundle_libraries) report.bundled = bundle_libraries(o.binary, binaries);
    if (o.output.has_parent_path()) fs::create_directories(o.output.parent_path());
    fmi::write_archive(staging.path(), o.output);
    return report;
}

}  // namespace cargodyn::fmu
