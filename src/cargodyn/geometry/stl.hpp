// STL tank surfaces: read (binary or ASCII, detected from the content) and write, with vertex
// welding so the topology of an STL triangle soup can be checked. Reference: the STL format as
// specified by 3D Systems (1989); docs/models/tank_geometry.md.
#pragma once

#include "cargodyn/geometry/triangle_mesh.hpp"

#include <filesystem>

namespace cargodyn::geometry {

/// STL encoding to write.
enum class StlFormat { binary, ascii };

/// Reads an STL file. A file is ASCII when it starts with "solid" and parses as ASCII; otherwise
/// it must be binary with size 84 + 50 n for its triangle count n (binary headers may also start
/// with "solid"). Corners closer than a weld tolerance are merged into one vertex: 1e-9 of the
/// bounding-box diagonal for ASCII, 1e-6 for binary (single-precision coordinates). Facet normals
/// in the file are ignored: orientation comes from the vertex order. Regions: an ASCII file with
/// several solids gives region = solid index; a binary file written by write_stl keeps its
/// regions in the attribute field (marked in the header); other files give no regions.
/// Throws IoError naming the file and the problem (missing file, truncated binary, bad ASCII
/// token with its line number).
TriangleMesh read_stl(const std::filesystem::path& path);

/// Writes mesh as STL. ASCII writes one solid per region ("region_<k>") with 17 significant
/// digits, so read_stl returns the same mesh; binary stores single-precision coordinates and the
/// region in each triangle's attribute field. Throws IoError when the file cannot be written.
void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh, StlFormat format);

}  // namespace cargodyn::geometry
