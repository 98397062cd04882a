#include "cargodyn/io/liquid_checkpoint.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cstring>
#include <fstream>
#include <unistd.h>

namespace cargodyn::io {

namespace {

constexpr char magic[8] = {'C', 'D', 'Y', 'N', 'L', 'I', 'Q', 'D'};

template <class T>
void write_pod(std::ostream& out, const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
void write_array(std::ostream& out, const std::vector<T>& v) {
    write_pod(out, static_cast<std::uint64_t>(v.size()));
    out.write(reinterpret_cast<const char*>(v.data()),
              static_cast<std::streamsize>(v.size() * sizeof(T)));
}

class Reader {
public:
    Reader(std::istream& in, const std::string& label) : in_(in), label_(label) {}
    template <class T>
    T pod(const char* what) {
        T v;
        in_.read(reinterpret_cast<char*>(&v), sizeof(T));
        if (!in_) fail(what);
        return v;
    }
    template <class T>
    std::vector<T> array(const char* what, std::uint64_t expected = ~0ull) {
        const auto n = pod<std::uint64_t>(what);
        if (expected != ~0ull && n != expected)
            throw IoError(fmt::format("{}: liquid checkpoint field '{}' has {} entries, expected {}",
                                      label_, what, n, expected));
        if (n > (1ull << 34)) fail(what);
        std::vector<T> v(n);
        in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
        if (!in_) fail(what);
        return v;
    }
    [[noreturn]] void fail(const char* what) const {
        throw IoError(fmt::format(
            "{}: liquid checkpoint is truncated or corrupt (while reading '{}')", label_, what));
    }

private:
    std::istream& in_;
    const std::string& label_;
};

}  // namespace

void write_liquid_checkpoint(std::ostream& out, const cargo::LiquidCargo& cargo,
                             const std::string& fingerprint) {
    out.write(magic, sizeof magic);
    write_pod(out, liquid_checkpoint_version);
    write_pod(out, cargo.time());
    write_array(out, std::vector<char>(fingerprint.begin(), fingerprint.end()));
    const auto& p = cargo.particles();
    write_array(out, p.x), write_array(out, p.v), write_array(out, p.omega);
    write_array(out, p.wall_history), write_array(out, p.force), write_array(out, p.torque);
    write_array(out, p.radius), write_array(out, p.mass), write_array(out, p.inertia);
    write_array(out, p.material), write_array(out, p.id);
    write_array(out, cargo.fluid().density);
    write_array(out, cargo.fill_surface_height());
}

void write_liquid_checkpoint(const std::filesystem::path& file, const cargo::LiquidCargo& cargo,
                             const std::string& fingerprint) {
    const auto tmp = file.string() + fmt::format(".tmp-{}", ::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError(fmt::format("{}: cannot create checkpoint", tmp));
        write_liquid_checkpoint(out, cargo, fingerprint);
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

bool is_liquid_checkpoint(std::istream& in) {
    const auto start = in.tellg();
    char head[8] = {};
    in.read(head, sizeof head);
    const bool yes = in && std::memcmp(head, magic, sizeof magic) == 0;
    in.clear();
    in.seekg(start);
    return yes;
}

LiquidCheckpoint read_liquid_checkpoint(std::istream& in, const std::string& label) {
    char head[8];
    in.read(head, sizeof head);
    if (!in || std::memcmp(head, magic, sizeof magic) != 0)
        throw IoError(fmt::format("{}: not a cargodyn liquid checkpoint (bad magic; a granular "
                                  "checkpoint for a liquid cargo?)",
                                  label));
    Reader r(in, label);
    const auto version = r.pod<std::uint32_t>("version");
    if (version != liquid_checkpoint_version)
        throw IoError(fmt::format("{}: liquid checkpoint version {}, this cargodyn reads version {}",
                                  label, version, liquid_checkpoint_version));
    LiquidCheckpoint c;
    c.time = r.pod<double>("time");
    const auto text = r.array<char>("fingerprint");
    c.fingerprint.assign(text.begin(), text.end());
    auto& p = c.state.particles;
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
    c.state.fluid.density = r.array<double>("density", n);
    c.state.surface_height = r.array<double>("surface_height");
    for (std::uint32_t id : p.id)
        if (id >= n) throw IoError(fmt::format("{}: checkpoint particle id {} out of range", label, id));
    for (double rho : c.state.fluid.density)
        if (!(rho > 0.0)) throw IoError(fmt::format("{}: checkpoint density {} not positive", label, rho));
    return c;
}

LiquidCheckpoint read_liquid_checkpoint(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw IoError(fmt::format("{}: cannot open checkpoint (file not found?)", file.string()));
    return read_liquid_checkpoint(in, file.string());
}

}  // namespace cargodyn::io
