// STL reader and writer with format detection and vertex welding. Reference: 3D Systems STL
// format (1989): binary = 80-byte header, uint32 count, 50 bytes per triangle (12 float32 and a
// uint16 attribute), little-endian; ASCII = solid/facet/outer loop/vertex/endloop/endfacet.
#include "cargodyn/geometry/stl.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace cargodyn::geometry {
namespace {

/// Header marker of binary files whose attribute field holds the region.
constexpr std::string_view region_marker = "cargodyn STL, attribute = region";

constexpr double ascii_weld_tolerance = 1e-9;   ///< relative to the bounding-box diagonal
constexpr double binary_weld_tolerance = 1e-6;  ///< float32 carries about 7 digits

/// Triangle soup as read: three corners per triangle.
struct Soup {
    std::vector<Vec3> corners;
    std::vector<int> region;  ///< per triangle, or empty
};

struct CellKey {
    std::int64_t i, j, k;
    bool operator==(const CellKey&) const = default;
};
struct CellKeyHash {
    std::size_t operator()(const CellKey& c) const {
        std::uint64_t h = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(c.k) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

/// Merges corners within tolerance (relative to the bounding-box diagonal) into shared vertices.
/// A hash grid with cell = tolerance: a match lies in the same or a neighbouring cell.
TriangleMesh weld(const Soup& soup, double relative_tolerance) {
    BoundingBox box;
    for (const Vec3& c : soup.corners) box.extend(c);
    const double tolerance = relative_tolerance * box.diagonal();

    TriangleMesh mesh;
    mesh.region = soup.region;
    mesh.triangles.resize(soup.corners.size() / 3);
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellKeyHash> cells;
    cells.reserve(soup.corners.size());
    const double inverse_cell = tolerance > 0.0 ? 1.0 / tolerance : 0.0;
    const Vec3 origin = box.empty() ? Vec3::Zero() : box.min;

    auto find_in = [&](const CellKey& key, const Vec3& p) -> std::optional<std::uint32_t> {
        const auto it = cells.find(key);
        if (it == cells.end()) return std::nullopt;
        for (std::uint32_t v : it->second)
            if ((mesh.vertices[v] - p).norm() <= tolerance) return v;
        return std::nullopt;
    };

    for (std::size_t n = 0; n < soup.corners.size(); ++n) {
        const Vec3& p = soup.corners[n];
        const Vec3 scaled = (p - origin) * inverse_cell;
        const CellKey key{static_cast<std::int64_t>(std::floor(scaled.x())),
                          static_cast<std::int64_t>(std::floor(scaled.y())),
                          static_cast<std::int64_t>(std::floor(scaled.z()))};
        std::optional<std::uint32_t> match = find_in(key, p);
        for (int di = -1; di <= 1 && !match && tolerance > 0.0; ++di)
            for (int dj = -1; dj <= 1 && !match; ++dj)
                for (int dk = -1; dk <= 1 && !match; ++dk)
                    if (di || dj || dk) match = find_in({key.i + di, key.j + dj, key.k + dk}, p);
        if (!match) {
            match = static_cast<std::uint32_t>(mesh.vertices.size());
            mesh.vertices.push_back(p);
            cells[key].push_back(*match);
        }
        mesh.triangles[n / 3][n % 3] = *match;
    }
    return mesh;
}

std::string read_file(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw IoError(fmt::format("STL file '{}' does not exist", path.string()));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(fmt::format("STL file '{}' cannot be opened", path.string()));
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw IoError(fmt::format("STL file '{}': read failed", path.string()));
    return std::move(content).str();
}

/// Whitespace tokens of an ASCII STL with their line numbers.
class Tokens {
  public:
    explicit Tokens(std::string_view text) : text_(text) {}

    /// Next token, or an empty view at the end of the text.
    std::string_view next() {
        skip_space();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }
    /// Skips the rest of the current line (solid names).
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }
    int line() const { return line_; }
    bool at_end() {
        skip_space();
        return pos_ >= text_.size();
    }

  private:
    void skip_space() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            if (text_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

/// Parses ASCII STL; returns the error message (file:line: what) instead of throwing, so the
/// caller can fall back to binary for a binary file whose header starts with "solid".
std::optional<std::string> parse_ascii(const std::string& text, const std::string& file,
                                       Soup& soup) {
    Tokens tokens(text);
    auto error = [&](std::string_view expected, std::string_view found) {
        return fmt::format("STL file '{}':{}: expected {}, found '{}'", file, tokens.line(),
                           expected, found.empty() ? std::string_view("end of file") : found);
    };
    auto number = [&](double& value) -> std::optional<std::string> {
        const std::string_view token = tokens.next();
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (token.empty() || ec != std::errc() || end != token.data() + token.size() ||
            !std::isfinite(value))
            return error("a finite number", token);
        return std::nullopt;
    };
    auto keyword = [&](std::string_view expected) -> std::optional<std::string> {
        const std::string_view token = tokens.next();
        if (token != expected) return error(fmt::format("'{}'", expected), token);
        return std::nullopt;
    };

    int solid = 0;
    while (!tokens.at_end()) {
        if (auto e = keyword("solid")) return e;
        tokens.skip_line();
        while (true) {
            const std::string_view token = tokens.next();
            if (token == "endsolid") {
                tokens.skip_line();
                break;
            }
            if (token != "facet") return error("'facet' or 'endsolid'", token);
            if (auto e = keyword("normal")) return e;
            double ignored;
            for (int i = 0; i < 3; ++i)
                if (auto e = number(ignored)) return e;
            if (auto e = keyword("outer")) return e;
            if (auto e = keyword("loop")) return e;
            for (int corner = 0; corner < 3; ++corner) {
                if (auto e = keyword("vertex")) return e;
                Vec3 p;
                for (int i = 0; i < 3; ++i)
                    if (auto e = number(p[i])) return e;
                soup.corners.push_back(p);
            }
            if (auto e = keyword("endloop")) return e;
            if (auto e = keyword("endfacet")) return e;
            soup.region.push_back(solid);
        }
        ++solid;
    }
    if (solid == 0) return error("'solid'", "");
    // one solid: no compartments recorded
    if (solid == 1) soup.region.clear();
    return std::nullopt;
}

template <class T>
T read_le(const char* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

Soup parse_binary(const std::string& data, const std::string& file) {
    if (data.size() < 84)
        throw IoError(fmt::format(
            "STL file '{}' is {} bytes: too short for a binary STL (at least 84) and not ASCII "
            "(does not start with 'solid')",
            file, data.size()));
    const auto count = read_le<std::uint32_t>(data.data() + 80);
    const std::uint64_t expected = 84 + 50ull * count;
    if (data.size() != expected)
        throw IoError(fmt::format(
            "STL file '{}' is a truncated or malformed binary STL: its header announces {} "
            "triangles ({} bytes), but the file has {} bytes",
            file, count, expected, data.size()));
    const bool has_region = std::string_view(data.data(), 80).starts_with(region_marker);

    Soup soup;
    soup.corners.reserve(3ull * count);
    if (has_region) soup.region.reserve(count);
    for (std::uint32_t t = 0; t < count; ++t) {
        const char* record = data.data() + 84 + 50ull * t;
        for (int corner = 0; corner < 3; ++corner) {
            Vec3 p;
            for (int i = 0; i < 3; ++i) p[i] = read_le<float>(record + 12 + 12 * corner + 4 * i);
            if (!p.allFinite())
                throw IoError(
                    fmt::format("STL file '{}': triangle {} has a non-finite vertex", file, t));
            soup.corners.push_back(p);
        }
        if (has_region) soup.region.push_back(read_le<std::uint16_t>(record + 48));
    }
    return soup;
}

bool starts_with_solid(const std::string& data) {
    std::size_t i = 0;
    while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
    return std::string_view(data).substr(i).starts_with("solid");
}

Vec3 unit_normal(const TriangleMesh& mesh, std::size_t t) {
    const Vec3 n = area_normal(mesh, t);
    const double length = n.norm();
    return length > 0.0 ? Vec3(n / length) : Vec3::Zero();
}

void write_ascii(std::ofstream& out, const TriangleMesh& mesh) {
    const int regions = mesh.region.empty() ? 1 : region_count(mesh);
    for (int r = 0; r < regions; ++r) {
        const std::string name = mesh.region.empty() ? "cargodyn" : fmt::format("region_{}", r);
        out << "solid " << name << '\n';
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            if (region_of(mesh, t) != r) continue;
            const Vec3 n = unit_normal(mesh, t);
            out << fmt::format("  facet normal {:.9g} {:.9g} {:.9g}\n    outer loop\n", n.x(),
                               n.y(), n.z());
            for (auto v : mesh.triangles[t]) {
                const Vec3& p = mesh.vertices[v];
                out << fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
            }
            out << "    endloop\n  endfacet\n";
        }
        out << "endsolid " << name << '\n';
    }
}

void write_binary(std::ofstream& out, const TriangleMesh& mesh, const std::string& file) {
    if (mesh.triangles.size() > UINT32_MAX)
        throw IoError(fmt::format("STL file '{}': too many triangles for binary STL", file));
    char header[80] = {};
    const std::string_view text =
        mesh.region.empty() ? std::string_view("cargodyn binary STL") : region_marker;
    std::memcpy(header, text.data(), text.size());
    out.write(header, 80);
    const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        float record[12];
        const Vec3 n = unit_normal(mesh, t);
        for (int i = 0; i < 3; ++i) record[i] = static_cast<float>(n[i]);
        for (int corner = 0; corner < 3; ++corner)
            for (int i = 0; i < 3; ++i)
                record[3 + 3 * corner + i] =
                    static_cast<float>(mesh.vertices[mesh.triangles[t][corner]][i]);
        const int region = region_of(mesh, t);
        if (region < 0 || region > UINT16_MAX)
            throw IoError(fmt::format(
                "STL file '{}': region {} of triangle {} does not fit the 16-bit attribute", file,
                region, t));
        const auto attribute = static_cast<std::uint16_t>(region);
        out.write(reinterpret_cast<const char*>(record), sizeof record);
        out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& path) {
    const std::string file = path.string();
    const std::string data = read_file(path);

    if (starts_with_solid(data)) {
        Soup soup;
        const std::optional<std::string> ascii_error = parse_ascii(data, file, soup);
        if (!ascii_error) return weld(soup, ascii_weld_tolerance);
        // a binary header may start with "solid": trust the size before reporting ASCII errors
        const bool binary_size =
            data.size() >= 84 &&
            data.size() == 84 + 50ull * read_le<std::uint32_t>(data.data() + 80);
        // control bytes mean binary (so a truncated binary gets the binary diagnosis)
        const bool has_control_bytes = std::any_of(data.begin(), data.end(), [](char ch) {
            const auto u = static_cast<unsigned char>(ch);
            return u < 32 && !std::isspace(u);
        });
        if (!binary_size && !has_control_bytes) throw IoError(*ascii_error);
    }
    return weld(parse_binary(data, file), binary_weld_tolerance);
}

void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh, StlFormat format) {
    const std::string file = path.string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(fmt::format("STL file '{}' cannot be opened for writing", file));
    if (format == StlFormat::ascii)
        write_ascii(out, mesh);
    else
        write_binary(out, mesh, file);
    out.close();
    if (!out) throw IoError(fmt::format("STL file '{}': write failed", file));
}

}  // namespace cargodyn::geometry
