// Compartment bounds and volumes, region by region. Reference: docs/models/tank_geometry.md.
#include "cargodyn/geometry/compartment.hpp"

namespace cargodyn::geometry {

std::vector<Compartment> compartments(const TriangleMesh& mesh) {
    std::vector<Compartment> out;
    for (int r = 0; r < region_count(mesh); ++r) {
        const TriangleMesh part = extract_region(mesh, r);
        if (part.triangles.empty()) continue;
        const BoundingBox box = bounding_box(part);
        Compartment c;
        c.region = r;
        c.min = box.min;
        c.max = box.max;
        c.volume = enclosed_volume(part);
        c.centroid = c.volume != 0.0 ? volume_centroid(part) : box.centre();
        out.push_back(c);
    }
    return out;
}

}  // namespace cargodyn::geometry
