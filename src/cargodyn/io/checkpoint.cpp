#include "cargodyn/io/checkpoint.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <cstring>
#include <fstream>
#include <unistd.h>

namespace cargodyn::io {

namespace {

constexpr char magic[8] = {'C', 'D', 'Y', 'N', 'C', 'K', 'P', 'T'};

class Writer {
  public:
    explicit Writer(std::ostream& out) : out_(out) {}
    template <class T>
    void pod(const T& v) {
        out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <class T>
    void array(const std::vector<T>& v) {
        pod(static_cast<std::uint64_t>(v.size()));
        out_.write(reinterpret_cast<const char*>(v.data()),
                   static_cast<std::streamsize>(v.size() * sizeof(T)));
    }

  private:
    std::ostream& out_;
};

class Reader {
  public:
    Reader(std::istream& in, const std::string& file) : in_(in), file_(file) {}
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
            throw IoError(fmt::format("{}: checkpoint field '{}' has {} entries, expected {}",
                                      file_, what, n, expected));
        if (n > (1ull << 34)) fail(what);
        std::vector<T> v(n);
        in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
        if (!in_) fail(what);
        return v;
    }
    [[noreturn]] void fail(const char* what) const {
        throw IoError(fmt::format("{}: checkpoint is truncated or corrupt (while reading '{}')",
                                  file_, what));
    }

  private:
    std::istream& in_;
    const std::string& file_;
};

}  // namespace

void write_checkpoint(std::ostream& out, const cargo::ParticleCargo& cargo,
                      const std::string& fingerprint) {
    Writer w(out);
    out.write(magic, sizeof magic);
    w.pod(checkpoint_version);
    w.pod(cargo.time());
    w.pod(cargo.time_step());
    std::vector<char> text(fingerprint.begin(), fingerprint.end());
    w.array(text);
    const auto& p = cargo.particles();
    w.array(p.x), w.array(p.v), w.array(p.omega), w.array(p.wall_history);
    w.array(p.force), w.array(p.torque), w.array(p.radius), w.array(p.mass);
    w.array(p.inertia), w.array(p.material), w.array(p.id);
    const auto at_build = cargo.dem().positions_at_build();
    w.array(std::vector<Vec3>(at_build.begin(), at_build.end()));
    w.array(cargo.dem().pair_history(p));
}

void write_checkpoint(const std::filesystem::path& file, const cargo::ParticleCargo& cargo,
                      const std::string& fingerprint) {
    const auto tmp = file.string() + fmt::format(".tmp-{}", ::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError(fmt::format("{}: cannot create checkpoint", tmp));
        write_checkpoint(out, cargo, fingerprint);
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

CargoCheckpoint read_checkpoint(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw IoError(
            fmt::format("{}: cannot open checkpoint (file not found?)", file.string()));
    return read_checkpoint(in, file.string());
}

CargoCheckpoint read_checkpoint(std::istream& in, const std::string& file) {
    char head[8];
    in.read(head, sizeof head);
    if (!in || std::memcmp(head, magic, sizeof magic) != 0)
        throw IoError(fmt::format("{}: not a cargodyn checkpoint (bad magic)", file));
    Reader r(in, file);
    const auto version = r.pod<std::uint32_t>("version");
    if (version != checkpoint_version)
        throw IoError(fmt::format("{}: checkpoint version {}, this cargodyn reads version {}",
                                  file, version, checkpoint_version));
    CargoCheckpoint c;
    c.time = r.pod<double>("time");
    c.time_step = r.pod<double>("time_step");
    const auto text = r.array<char>("fingerprint");
    c.fingerprint.assign(text.begin(), text.end());
    auto& p = c.particles;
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
    c.positions_at_build = r.array<Vec3>("positions_at_build", n);
    c.pair_history = r.array<dem::PairHistoryEntry>("pair_history");
    for (std::uint32_t id : p.id)
        if (id >= n)
            throw IoError(
                fmt::format("{}: checkpoint particle id {} out of range", file, id));
    return c;
}

void restore_checkpoint(cargo::ParticleCargo& cargo, CargoCheckpoint checkpoint) {
    if (checkpoint.particles.size() != cargo.particles().size())
        throw IoError(fmt::format("checkpoint has {} particles, the cargo {}",
                                  checkpoint.particles.size(), cargo.particles().size()));
    cargo.particles() = std::move(checkpoint.particles);
    cargo.restore(checkpoint.time, checkpoint.positions_at_build, checkpoint.pair_history);
}

}  // namespace cargodyn::io
