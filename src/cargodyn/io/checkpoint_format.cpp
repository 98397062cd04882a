#include "cargodyn/io/checkpoint_format.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cstring>
#include <unistd.h>

namespace cargodyn::io::detail {

CheckpointWriter::CheckpointWriter(std::ostream& out, const CheckpointFormat& format) : out_(out) {
    out_.write(format.magic.data(), static_cast<std::streamsize>(format.magic.size()));
    pod(format.version);
}

CheckpointReader::CheckpointReader(std::istream& in, const std::string& label,
                                   const CheckpointFormat& format)
    : in_(in), label_(label), kind_(format.kind) {
    char head[sizeof format.magic];
    in_.read(head, sizeof head);
    if (!in_ || std::memcmp(head, format.magic.data(), sizeof head) != 0)
        throw IoError(fmt::format("{}: {}", label_, format.bad_magic));
    const auto version = pod<std::uint32_t>("version");
    if (version != format.version)
        throw IoError(fmt::format("{}: {} version {}, this cargodyn reads version {}", label_,
                                  kind_, version, format.version));
}

std::string CheckpointReader::text(const char* what) {
    const auto chars = array<char>(what);
    return std::string(chars.begin(), chars.end());
}

void CheckpointReader::fail(const char* what) const {
    throw IoError(fmt::format("{}: {} is truncated or corrupt (while reading '{}')", label_, kind_,
                              what));
}

void CheckpointReader::fail_size(const char* what, std::uint64_t n,
                                 std::uint64_t expected) const {
    throw IoError(fmt::format("{}: {} field '{}' has {} entries, expected {}", label_, kind_, what,
                              n, expected));
}

void write_particle_set(CheckpointWriter& w, const particles::ParticleSet& p) {
    w.array(p.x), w.array(p.v), w.array(p.omega), w.array(p.wall_history);
    w.array(p.force), w.array(p.torque), w.array(p.radius), w.array(p.mass);
    w.array(p.inertia), w.array(p.material), w.array(p.id);
}

particles::ParticleSet read_particle_set(CheckpointReader& r) {
    particles::ParticleSet p;
    p.x = r.array<Vec3>("x");
    const std::uint64_t n = p.x.size();
    p.v = r.array<Vec3>("v", n);
    p.omega = r.array<Vec3>("omega", n);
    p.wall_history = r.array<particles::WallHistory>("wall_history", n);
    p.force = r.array<Vec3>("force", n);
    p.torque = r.array<Vec3>("torque", n);
    p.radius = r.array<double>("radius", n);
    p.mass = r.array<double>("mass", n);
    p.inertia = r.array<double>("inertia", n);
    p.material = r.array<std::uint16_t>("material", n);
    p.id = r.array<std::uint32_t>("id", n);
    return p;
}

void check_particle_ids(const particles::ParticleSet& p, const std::string& label) {
    const std::size_t n = p.size();
    for (std::uint32_t id : p.id)
        if (id >= n)
            throw IoError(fmt::format("{}: checkpoint particle id {} out of range", label, id));
}

void write_checkpoint_file(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write) {
    const auto tmp = file.string() + fmt::format(".tmp-{}", ::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError(fmt::format("{}: cannot create checkpoint", tmp));
        write(out);
        out.flush();
        if (!out) {
            std::filesystem::remove(tmp);
            throw IoError(fmt::format("{}: write failed (disk full?)", tmp));
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp);
        throw IoError(fmt::format("{}: cannot rename checkpoint into place: {}", file.string(),
                                  ec.message()));
    }
}

std::ifstream open_checkpoint_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw IoError(fmt::format("{}: cannot open checkpoint (file not found?)", file.string()));
    return in;
}

bool has_magic(std::istream& in, const CheckpointFormat& format) {
    const auto start = in.tellg();
    char head[sizeof format.magic] = {};
    in.read(head, sizeof head);
    const bool yes = in && std::memcmp(head, format.magic.data(), sizeof head) == 0;
    in.clear();
    in.seekg(start);
    return yes;
}

}  // namespace cargodyn::io::detail
