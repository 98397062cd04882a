// The versioned binary container both checkpoints share (checkpoint.cpp, liquid_checkpoint.cpp):
// an 8-byte magic, a format version, then plain values and length-prefixed arrays in native byte
// order. Each checkpoint lists its own fields; this file frames them and reports damage.
#pragma once

#include "cargodyn/particles/particle_set.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace cargodyn::io::detail {

/// What tells one checkpoint kind from another, and how its messages name it.
struct CheckpointFormat {
    std::array<char, 8> magic;  ///< first bytes of the file
    std::uint32_t version;      ///< readers reject other versions
    const char* kind;           ///< "checkpoint", "liquid checkpoint": used in messages
    const char* bad_magic;      ///< the message (after "label: ") for a file of another kind
};

/// Writes the magic and version, then fields in the order called.
class CheckpointWriter {
public:
    CheckpointWriter(std::ostream& out, const CheckpointFormat& format);

    template <class T>
    void pod(const T& v) {
        out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    /// The size as a std::uint64_t, then the elements.
    template <class T>
    void array(const std::vector<T>& v) {
        pod(static_cast<std::uint64_t>(v.size()));
        out_.write(reinterpret_cast<const char*>(v.data()),
                   static_cast<std::streamsize>(v.size() * sizeof(T)));
    }
    /// A string as an array of char.
    void text(const std::string& s) { array(std::vector<char>(s.begin(), s.end())); }

private:
    std::ostream& out_;
};

/// Checks the magic and version, then reads fields in the order written. Throws IoError naming
/// `label`, the field and the problem.
class CheckpointReader {
public:
    CheckpointReader(std::istream& in, const std::string& label, const CheckpointFormat& format);

    template <class T>
    T pod(const char* what) {
        T v;
        in_.read(reinterpret_cast<char*>(&v), sizeof(T));
        if (!in_) fail(what);
        return v;
    }
    /// An array written by CheckpointWriter::array; `expected` entries unless any_size.
    template <class T>
    std::vector<T> array(const char* what, std::uint64_t expected = any_size) {
        const auto n = pod<std::uint64_t>(what);
        if (expected != any_size && n != expected) fail_size(what, n, expected);
        if (n > max_entries) fail(what);
        std::vector<T> v(n);
        in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
        if (!in_) fail(what);
        return v;
    }
    std::string text(const char* what);
    [[noreturn]] void fail(const char* what) const;
    const std::string& label() const { return label_; }

    static constexpr std::uint64_t any_size = ~0ull;

private:
    static constexpr std::uint64_t max_entries = 1ull << 34;  ///< more means a corrupt size
    [[noreturn]] void fail_size(const char* what, std::uint64_t n, std::uint64_t expected) const;

    std::istream& in_;
    const std::string& label_;
    const char* kind_;
};

/// Every field of a ParticleSet, in the order both checkpoints store them.
void write_particle_set(CheckpointWriter& w, const particles::ParticleSet& p);
/// Read what write_particle_set wrote; all fields the size of the first.
particles::ParticleSet read_particle_set(CheckpointReader& r);
/// Throws IoError unless every id is below the particle count.
void check_particle_ids(const particles::ParticleSet& p, const std::string& label);

/// Write through `write` into a temporary file, then rename it to `file`. Throws IoError.
void write_checkpoint_file(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);
/// Open `file` for reading. Throws IoError when it cannot be opened.
std::ifstream open_checkpoint_file(const std::filesystem::path& file);
/// True when the stream starts with `format`'s magic; the stream is rewound.
bool has_magic(std::istream& in, const CheckpointFormat& format);

}  // namespace cargodyn::io::detail
