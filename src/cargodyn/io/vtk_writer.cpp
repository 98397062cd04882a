// VTK XML PolyData writer; see vtk_writer.hpp.
//
// Design note: arrays go into one <AppendedData encoding="raw"> block (header_type UInt64,
// little-endian), each preceded by its byte count, which ParaView reads directly and which
// keeps doubles exact. Base64 inline data was rejected: a third larger and slower to write for
// nothing a reader needs. Offsets of the cell arrays are end positions (VTK XML convention).

#include "cargodyn/io/vtk_writer.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/run_directory.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <ostream>

namespace cargodyn::io {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the VTK writer declares byte_order=\"LittleEndian\"");

/// XML attribute text with &, <, > and " escaped.
std::string xml_escaped(const std::string& s) {
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

/// One data array: its XML description and its values as raw bytes.
struct DataArray {
    std::string name;
    const char* type;  ///< "Float64" or "Int64"
    int components;
    std::vector<double> reals;           ///< Float64 values
    std::vector<std::int64_t> integers;  ///< Int64 values

    std::size_t count() const { return reals.empty() ? integers.size() : reals.size(); }
    std::size_t bytes() const { return count() * 8; }
};

DataArray real_array(std::string name, int components) {
    return {std::move(name), "Float64", components, {}, {}};
}
DataArray integer_array(std::string name) { return {std::move(name), "Int64", 1, {}, {}}; }

/// Writes a PolyData file from its point data, points and one kind of cell (verts or polys).
class PolyDataFile {
  public:
    PolyDataFile(VtkEncoding encoding, std::size_t points) : encoding_(encoding), points_(points) {}

    void write(std::ostream& out, const std::vector<DataArray>& point_data, const DataArray& points,
               const char* cell_kind, std::size_t cells, const DataArray& connectivity,
               const DataArray& offsets) {
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
               "header_type=\"UInt64\">\n"
            << "  <PolyData>\n"
            << fmt::format(
                   "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" "
                   "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                   points_, std::string(cell_kind) == "Verts" ? cells : 0,
                   std::string(cell_kind) == "Polys" ? cells : 0);

        // headers in file order; appended arrays follow in the same order
        std::vector<const DataArray*> appended;
        if (!point_data.empty()) {
            out << "      <PointData>\n";
            for (const auto& a : point_data) header(out, a, "        ", appended);
            out << "      </PointData>\n";
        }
        out << "      <Points>\n";
        header(out, points, "        ", appended);
        out << "      </Points>\n";
        out << "      <" << cell_kind << ">\n";
        header(out, connectivity, "        ", appended);
        header(out, offsets, "        ", appended);
        out << "      </" << cell_kind << ">\n";
        out << "    </Piece>\n"
            << "  </PolyData>\n";

        // raw block: '_' then per array a UInt64 byte count and the values
        if (encoding_ == VtkEncoding::binary) {
            out << "  <AppendedData encoding=\"raw\">\n   _";
            for (const DataArray* a : appended) {
                const std::uint64_t n = a->bytes();
                out.write(reinterpret_cast<const char*>(&n), sizeof n);
                if (a->reals.empty())
                    out.write(reinterpret_cast<const char*>(a->integers.data()),
                              static_cast<std::streamsize>(n));
                else
                    out.write(reinterpret_cast<const char*>(a->reals.data()),
                              static_cast<std::streamsize>(n));
            }
            out << "\n  </AppendedData>\n";
        }
        out << "</VTKFile>\n";
    }

  private:
    void header(std::ostream& out, const DataArray& a, const char* indent,
                std::vector<const DataArray*>& appended) {
        const std::string components =
            a.components > 1 ? fmt::format(" NumberOfComponents=\"{}\"", a.components) : "";
        if (encoding_ == VtkEncoding::binary) {
            out << fmt::format(
                "{}<DataArray type=\"{}\" Name=\"{}\"{} format=\"appended\" "
                "offset=\"{}\"/>\n",
                indent, a.type, xml_escaped(a.name), components, offset_);
            offset_ += sizeof(std::uint64_t) + a.bytes();
            appended.push_back(&a);
            return;
        }
        out << fmt::format("{}<DataArray type=\"{}\" Name=\"{}\"{} format=\"ascii\">\n", indent,
                           a.type, xml_escaped(a.name), components);
        std::string line;
        for (std::size_t k = 0; k < a.count(); ++k) {
            if (!a.reals.empty()) {
                fmt::format_to(std::back_inserter(line), "{:.17g}", a.reals[k]);
            } else {
                fmt::format_to(std::back_inserter(line), "{}", a.integers[k]);
            }
            line += (k + 1) % 12 == 0 || k + 1 == a.count() ? '\n' : ' ';
        }
        out << line << indent << "</DataArray>\n";
    }

    VtkEncoding encoding_;
    std::size_t points_;
    std::uint64_t offset_ = 0;
};

void check_length(const std::filesystem::path& file, const char* field, std::size_t found,
                  std::size_t expected) {
    if (found != expected)
        throw IoError(
            fmt::format("{}: VTK field '{}': expected {} values (one per point), found {}",
                        file.string(), field, expected, found));
}

DataArray points_array(std::span<const Vec3> x) {
    DataArray a = real_array("Points", 3);
    a.reals.reserve(3 * x.size());
    for (const Vec3& p : x) a.reals.insert(a.reals.end(), {p.x(), p.y(), p.z()});
    return a;
}

}  // namespace

void write_particles_vtp(const std::filesystem::path& file, std::span<const Vec3> x,
                         std::span<const double> radius, std::span<const Vec3> v,
                         std::span<const std::uint64_t> id, std::span<const VtkPointScalar> extra,
                         VtkEncoding encoding) {
    const std::size_t n = x.size();
    check_length(file, "radius", radius.size(), n);
    check_length(file, "velocity", v.size(), n);
    if (!id.empty()) check_length(file, "id", id.size(), n);
    for (const auto& e : extra) check_length(file, e.name.c_str(), e.values.size(), n);

    // point data: the standard fields, then the caller's scalars
    std::vector<DataArray> point_data;
    point_data.push_back(real_array("radius", 1));
    point_data.back().reals.assign(radius.begin(), radius.end());
    DataArray velocity = real_array("velocity", 3);
    DataArray speed = real_array("speed", 1);
    for (const Vec3& u : v) {
        velocity.reals.insert(velocity.reals.end(), {u.x(), u.y(), u.z()});
        speed.reals.push_back(u.norm());
    }
    point_data.push_back(std::move(velocity));
    point_data.push_back(std::move(speed));
    DataArray ids = integer_array("id");
    for (std::size_t i = 0; i < n; ++i)
        ids.integers.push_back(static_cast<std::int64_t>(id.empty() ? i : id[i]));
    point_data.push_back(std::move(ids));
    for (const auto& e : extra) {
        point_data.push_back(real_array(e.name, 1));
        point_data.back().reals.assign(e.values.begin(), e.values.end());
    }

    // one vertex cell per point
    DataArray connectivity = integer_array("connectivity");
    DataArray offsets = integer_array("offsets");
    for (std::size_t i = 0; i < n; ++i) {
        connectivity.integers.push_back(static_cast<std::int64_t>(i));
        offsets.integers.push_back(static_cast<std::int64_t>(i + 1));
    }

    const DataArray points = points_array(x);
    write_file_atomically(file, [&](std::ostream& out) {
        PolyDataFile(encoding, n).write(out, point_data, points, "Verts", n, connectivity, offsets);
    });
}

void write_mesh_vtp(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
                    const std::vector<std::array<std::uint32_t, 3>>& triangles,
                    VtkEncoding encoding) {
    DataArray connectivity = integer_array("connectivity");
    DataArray offsets = integer_array("offsets");
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        for (const std::uint32_t k : triangles[t]) {
            if (k >= vertices.size())
                throw IoError(
                    fmt::format("{}: triangle {} names vertex {}, but the mesh has {} "
                                "vertices",
                                file.string(), t, k, vertices.size()));
            connectivity.integers.push_back(k);
        }
        offsets.integers.push_back(static_cast<std::int64_t>(3 * (t + 1)));
    }

    const DataArray points = points_array(vertices);
    write_file_atomically(file, [&](std::ostream& out) {
        PolyDataFile(encoding, vertices.size())
            .write(out, {}, points, "Polys", triangles.size(), connectivity, offsets);
    });
}

PvdIndex::PvdIndex(std::filesystem::path file) : file_(std::move(file)) {}

void PvdIndex::add(double time, const std::filesystem::path& dataset) {
    if (!std::isfinite(time) || (!entries_.empty() && time < entries_.back().time))
        throw IoError(fmt::format(
            "{}: data set {} at time {} s: expected a finite time not "
            "before the last one, {} s",
            file_.string(), dataset.string(), time, entries_.empty() ? 0.0 : entries_.back().time));
    std::filesystem::path relative = dataset;
    if (dataset.is_absolute()) {
        const std::filesystem::path folder =
            std::filesystem::absolute(file_).parent_path().lexically_normal();
        relative = dataset.lexically_normal().lexically_relative(folder);
        if (relative.empty()) relative = dataset;
    }
    entries_.push_back({time, relative.generic_string()});
    write();
}

void PvdIndex::write() const {
    write_file_atomically(file_, [&](std::ostream& out) {
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            << "  <Collection>\n";
        for (const Entry& e : entries_)
            out << fmt::format(
                "    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" "
                "file=\"{}\"/>\n",
                e.time, xml_escaped(e.dataset));
        out << "  </Collection>\n"
            << "</VTKFile>\n";
    });
}

}  // namespace cargodyn::io
