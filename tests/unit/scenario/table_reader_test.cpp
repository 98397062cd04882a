// TableReader: typed reads with ranges, unknown keys, and did-you-mean hints for typos.

#include "cargodyn/scenario/table_reader.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

namespace cargodyn::scenario {
namespace {

/// The message of the ScenarioError `read` throws; empty (and a test failure) when none.
template <class Read>
std::string error_of(Read read) {
    try {
        read();
    } catch (const ScenarioError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no ScenarioError";
    return "";
}

toml::table parse(std::string_view text) {
    return toml::parse(text, std::string_view("test.toml"));
}

TEST(TableReader, NumbersAcceptIntegersAndCheckTheRange) {
    const toml::table t = parse("a = 2\nb = 0.5\n");
    TableReader r(t, "test.toml", "x");
    EXPECT_EQ(r.number("a", Range::positive("m")), 2.0);
    EXPECT_EQ(r.number("b", Range::closed(0, 1)), 0.5);
    EXPECT_EQ(r.number("c", 7.0, Range::any()), 7.0);
    EXPECT_NO_THROW(r.finish());

    const std::string m = error_of([&] { r.number("a", {0.0, 1.0, false, true, "m"}); });
    EXPECT_EQ(m, "test.toml:1: key 'x.a': expected a number in [0, 1) [m], found 2");
}

TEST(TableReader, IntegerRejectsAFloat) {
    const toml::table t = parse("n = 2.0\n");
    TableReader r(t, "test.toml", "x");
    EXPECT_EQ(error_of([&] { r.integer("n", 1, 16); }),
              "test.toml:1: key 'x.n': expected an integer in [1, 16], found number 2");
}

TEST(TableReader, UnknownKeySuggestsTheKnownOne) {
    const toml::table t = parse("lenght = 1.0\n");
    TableReader r(t, "test.toml", "tank");
    r.number("length", 1.0, Range::positive("m"));
    EXPECT_EQ(error_of([&] { r.finish(); }),
              "test.toml:1: unknown key 'tank.lenght' in [tank] (did you mean 'length'?)");
}

TEST(TableReader, MissingRequiredKeyNamesAMisspeltOne) {
    const toml::table t = parse("\ndensty = 1.0\n");
    TableReader r(t, "test.toml", "g");
    EXPECT_EQ(error_of([&] { r.number("density", Range::positive()); }),
              "test.toml:2: unknown key 'g.densty' in [g] (did you mean 'density'?)");
}

TEST(TableReader, MissingRequiredKeyWithoutTypoSaysRequired) {
    const toml::table t = parse("other = 1\n");
    TableReader r(t, "test.toml", "g");
    const std::string m = error_of([&] { r.string("name"); });
    EXPECT_NE(m.find("key 'g.name': expected a string, found nothing (the key is required)"),
              std::string::npos)
        << m;
}

TEST(TableReader, Vector3NeedsThreeNumbers) {
    const toml::table t = parse("v = [1, 2]\nw = [1, \"a\", 3]\n");
    TableReader r(t, "test.toml", "m");
    EXPECT_NE(error_of([&] { r.vector3("v", {}, Range::any()); }).find("an array of three"),
              std::string::npos);
    EXPECT_NE(error_of([&] { r.vector3("w", {}, Range::any()); }).find("found string \"a\""),
              std::string::npos);
}

TEST(TableReader, RelativePathsStartAtTheScenarioFolder) {
    const toml::table t = parse("mesh = \"meshes/tank.stl\"\n");
    TableReader r(t, "/data/scenarios/a.toml", "tank");
    EXPECT_EQ(r.path("mesh"), std::filesystem::path("/data/scenarios/meshes/tank.stl"));
}

}  // namespace
}  // namespace cargodyn::scenario
