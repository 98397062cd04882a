// VTK XML PolyData (.vtp) files for ParaView: particle frames (points with radius, velocity,
// speed and id), triangle meshes (the tank), and the .pvd collection that lists frames by time.
// Format: "VTK File Formats", VTK User's Guide 11th ed., XML PolyData with appended raw data.
#pragma once

#include "cargodyn/core/types.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace cargodyn::io {

/// How the arrays of a .vtp file are stored.
enum class VtkEncoding {
    binary,  ///< appended raw little-endian Float64/Int64 data (compact, exact; the default)
    ascii,   ///< inline text, 17 significant digits (readable, about three times larger)
};

/// An extra per-point scalar written beside the standard fields (material, pressure, ...).
struct VtkPointScalar {
    std::string name;                ///< array name shown in ParaView
    std::span<const double> values;  ///< one value per point
};

/// Write one particle frame: points at `x`, point data "radius" [m], "velocity" [m/s],
/// "speed" [m/s] (|v|), "id" (`id`, or the index when `id` is empty) and the `extra` scalars;
/// one vertex cell per point so every representation in ParaView shows them. All spans must
/// have the length of `x`. Written to a temporary name and renamed; throws IoError.
void write_particles_vtp(const std::filesystem::path& file, std::span<const Vec3> x,
                         std::span<const double> radius, std::span<const Vec3> v,
                         std::span<const std::uint64_t> id = {},
                         std::span<const VtkPointScalar> extra = {},
                         VtkEncoding encoding = VtkEncoding::binary);

/// Write a triangle mesh: `vertices` [m] and `triangles` as vertex indices (each must be
/// smaller than vertices.size(), else IoError). Written to a temporary name and renamed.
void write_mesh_vtp(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
                    const std::vector<std::array<std::uint32_t, 3>>& triangles,
                    VtkEncoding encoding = VtkEncoding::binary);

/// A ParaView collection (.pvd) listing data files by time; rewritten (atomically) after each
/// add() so it is complete whenever the run stops.
class PvdIndex {
  public:
    /// The index file to write, e.g. RUN_DIR/particles.pvd; nothing is written until add().
    explicit PvdIndex(std::filesystem::path file);

    /// Append a data set at `time` [s] and rewrite the index. A relative `dataset` is taken as
    /// relative to the index's folder; an absolute one is written relative to it, so the run
    /// folder can be renamed or moved. Times must not decrease (IoError otherwise).
    void add(double time, const std::filesystem::path& dataset);

    const std::filesystem::path& file() const { return file_; }
    std::size_t size() const { return entries_.size(); }

  private:
    struct Entry {
        double time;          ///< [s]
        std::string dataset;  ///< path relative to the index's folder
    };
    void write() const;

    std::filesystem::path file_;
    std::vector<Entry> entries_;
};

}  // namespace cargodyn::io
