// VTK writer: files parse back with the declared counts, tags balance, appended arrays hold the
// bytes their headers promise, and values come back exactly (binary) or to 17 digits (ascii).

#include "cargodyn/io/vtk_writer.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace cargodyn::io {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Value of attribute `name` in the first tag `tag` of `xml`; empty when absent.
std::string attribute(const std::string& xml, const std::string& tag, const std::string& name) {
    const std::regex pattern("<" + tag + "[^>]*\\s" + name + "=\"([^\"]*)\"");
    std::smatch m;
    return std::regex_search(xml, m, pattern) ? m[1].str() : "";
}

/// True when every opening tag in `xml` is closed in order (self-closing tags count as both).
bool tags_balance(const std::string& xml) {
    std::vector<std::string> open;
    const std::regex tag("<(/?)([A-Za-z][A-Za-z0-9]*)[^>]*?(/?)>");
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator();
         ++it) {
        const auto& m = *it;
        if (m[3] == "/") continue;
        if (m[1] == "/") {
            if (open.empty() || open.back() != m[2]) return false;
            open.pop_back();
        } else {
            open.push_back(m[2]);
        }
    }
    return open.empty();
}

/// A .vtp file read back: the XML part, and each data array's values by name.
struct ParsedVtp {
    std::string xml;
    std::map<std::string, std::vector<double>> arrays;
    std::map<std::string, int> components;
};

/// Minimal reader of what write_*_vtp produces: appended raw (UInt64 headers) or ascii arrays.
ParsedVtp parse_vtp(const fs::path& file) {
    const std::string bytes = read_bytes(file);
    ParsedVtp out;
    const std::size_t appended = bytes.find("<AppendedData encoding=\"raw\">");
    out.xml = appended == std::string::npos ? bytes : bytes.substr(0, appended) + "</VTKFile>";
    const std::size_t data_start =
        appended == std::string::npos ? 0 : bytes.find('_', appended) + 1;

    const std::regex array(
        "<DataArray type=\"(\\w+)\" Name=\"(\\w+)\"( NumberOfComponents=\"(\\d)\")? "
        "format=\"(\\w+)\"( offset=\"(\\d+)\")?(/?)>");
    for (auto it = std::sregex_iterator(out.xml.begin(), out.xml.end(), array);
         it != std::sregex_iterator(); ++it) {
        const auto& m = *it;
        const std::string name = m[2];
        out.components[name] = m[4].matched ? std::stoi(m[4]) : 1;
        std::vector<double>& values = out.arrays[name];
        if (m[5] == "appended") {
            const std::size_t at = data_start + std::stoull(m[7]);
            std::uint64_t n = 0;
            std::memcpy(&n, bytes.data() + at, sizeof n);
            EXPECT_LE(at + sizeof n + n, bytes.size()) << name;
            for (std::size_t k = 0; k < n / 8; ++k) {
                const char* p = bytes.data() + at + sizeof n + 8 * k;
                if (m[1] == "Float64") {
                    double x;
                    std::memcpy(&x, p, 8);
                    values.push_back(x);
                } else {
                    std::int64_t i;
                    std::memcpy(&i, p, 8);
                    values.push_back(static_cast<double>(i));
                }
            }
        } else {
            const std::size_t begin = m.position(0) + m.length(0);
            const std::size_t end = out.xml.find("</DataArray>", begin);
            std::istringstream text(out.xml.substr(begin, end - begin));
            for (double x; text >> x;) values.push_back(x);
        }
    }
    return out;
}

class VtkWriterTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("cargodyn_vtk_test_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

const std::vector<Vec3> x = {{0.0, 0.0, 0.0}, {0.1, 0.2, 0.3}, {-1.0, 2.0, 1.0 / 3.0}};
const std::vector<double> radius = {0.01, 0.02, 0.015};
const std::vector<Vec3> v = {{3.0, 4.0, 0.0}, {0.0, 0.0, -1.0}, {1e-9, 0.0, 0.0}};

void expect_particle_frame(const ParsedVtp& p) {
    EXPECT_TRUE(tags_balance(p.xml)) << p.xml;
    EXPECT_EQ(attribute(p.xml, "VTKFile", "type"), "PolyData");
    EXPECT_EQ(attribute(p.xml, "Piece", "NumberOfPoints"), "3");
    EXPECT_EQ(attribute(p.xml, "Piece", "NumberOfVerts"), "3");

    ASSERT_EQ(p.arrays.at("Points").size(), 9u);
    EXPECT_EQ(p.components.at("Points"), 3);
    EXPECT_EQ(p.arrays.at("Points")[8], 1.0 / 3.0);
    EXPECT_EQ(p.arrays.at("radius"), radius);
    ASSERT_EQ(p.arrays.at("velocity").size(), 9u);
    EXPECT_EQ(p.components.at("velocity"), 3);
    EXPECT_EQ(p.arrays.at("speed"), (std::vector<double>{5.0, 1.0, 1e-9}));
    EXPECT_EQ(p.arrays.at("id"), (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(p.arrays.at("connectivity"), (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(p.arrays.at("offsets"), (std::vector<double>{1, 2, 3}));
}

TEST_F(VtkWriterTest, BinaryParticleFrameParsesBackExactly) {
    const fs::path file = dir_ / "frame.vtp";
    write_particles_vtp(file, x, radius, v);
    const ParsedVtp p = parse_vtp(file);
    expect_particle_frame(p);
    EXPECT_EQ(attribute(p.xml, "VTKFile", "header_type"), "UInt64");
}

TEST_F(VtkWriterTest, AsciiParticleFrameParsesBack) {
    const fs::path file = dir_ / "frame.vtp";
    write_particles_vtp(file, x, radius, v, {}, {}, VtkEncoding::ascii);
    const std::string bytes = read_bytes(file);
    EXPECT_EQ(bytes.find("AppendedData"), std::string::npos);
    expect_particle_frame(parse_vtp(file));
}

TEST_F(VtkWriterTest, IdsAndExtraScalarsAreWritten) {
    const fs::path file = dir_ / "frame.vtp";
    const std::vector<std::uint64_t> ids = {7, 8, 9};
    const std::vector<double> material = {0, 1, 1};
    const std::vector<VtkPointScalar> extra = {{"material", material}};
    write_particles_vtp(file, x, radius, v, ids, extra);
    const ParsedVtp p = parse_vtp(file);
    EXPECT_EQ(p.arrays.at("id"), (std::vector<double>{7, 8, 9}));
    EXPECT_EQ(p.arrays.at("material"), material);
}

TEST_F(VtkWriterTest, EmptyFrameIsStillWellFormed) {
    const fs::path file = dir_ / "empty.vtp";
    write_particles_vtp(file, {}, {}, {});
    const ParsedVtp p = parse_vtp(file);
    EXPECT_TRUE(tags_balance(p.xml));
    EXPECT_EQ(attribute(p.xml, "Piece", "NumberOfPoints"), "0");
    EXPECT_TRUE(p.arrays.at("Points").empty());
}

TEST_F(VtkWriterTest, FieldOfWrongLengthIsRejectedAndNothingWritten) {
    const fs::path file = dir_ / "frame.vtp";
    const std::vector<double> short_radius = {0.01};
    EXPECT_THROW(write_particles_vtp(file, x, short_radius, v), IoError);
    EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VtkWriterTest, TriangleMeshHasItsCounts) {
    // a tetrahedron
    const std::vector<Vec3> vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<std::array<std::uint32_t, 3>> triangles = {
        {0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const VtkEncoding encoding : {VtkEncoding::binary, VtkEncoding::ascii}) {
        const fs::path file = dir_ / "tank.vtp";
        write_mesh_vtp(file, vertices, triangles, encoding);
        const ParsedVtp p = parse_vtp(file);
        EXPECT_TRUE(tags_balance(p.xml));
        EXPECT_EQ(attribute(p.xml, "Piece", "NumberOfPoints"), "4");
        EXPECT_EQ(attribute(p.xml, "Piece", "NumberOfPolys"), "4");
        EXPECT_EQ(attribute(p.xml, "Piece", "NumberOfVerts"), "0");
        EXPECT_EQ(p.arrays.at("Points").size(), 12u);
        EXPECT_EQ(p.arrays.at("connectivity"),
                  (std::vector<double>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
        EXPECT_EQ(p.arrays.at("offsets"), (std::vector<double>{3, 6, 9, 12}));
    }
}

TEST_F(VtkWriterTest, TriangleWithBadVertexIndexIsRejected) {
    const std::vector<Vec3> vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    EXPECT_THROW(write_mesh_vtp(dir_ / "bad.vtp", vertices, {{0, 1, 3}}), IoError);
}

TEST_F(VtkWriterTest, PvdIndexListsEveryFrameWithRelativePaths) {
    PvdIndex index(dir_ / "particles.pvd");
    index.add(0.0, "particles/frame_0000.vtp");
    index.add(0.05, dir_ / "particles" / "frame_0001.vtp");
    ASSERT_EQ(index.size(), 2u);

    const std::string xml = read_bytes(dir_ / "particles.pvd");
    EXPECT_TRUE(tags_balance(xml)) << xml;
    EXPECT_EQ(attribute(xml, "VTKFile", "type"), "Collection");
    EXPECT_NE(xml.find("timestep=\"0\" group=\"\" part=\"0\" file=\"particles/frame_0000.vtp\""),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("timestep=\"0.050000000000000003\" group=\"\" part=\"0\" "
                       "file=\"particles/frame_0001.vtp\""),
              std::string::npos)
        << xml;
}

TEST_F(VtkWriterTest, PvdIndexRejectsTimeGoingBack) {
    PvdIndex index(dir_ / "particles.pvd");
    index.add(1.0, "a.vtp");
    EXPECT_THROW(index.add(0.5, "b.vtp"), IoError);
    EXPECT_EQ(index.size(), 1u);
}

}  // namespace
}  // namespace cargodyn::io
