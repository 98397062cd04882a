// JsonValue: escaping per RFC 8259, nesting, insertion order, non-finite numbers as null.

#include "cargodyn/io/json_writer.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace cargodyn::io {
namespace {

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
    EXPECT_EQ(json_quote("plain"), "\"plain\"");
    EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(json_quote("line\nnext\ttab\r\b\f"), "\"line\\nnext\\ttab\\r\\b\\f\"");
    EXPECT_EQ(json_quote(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
    EXPECT_EQ(json_quote("gr\xc3\xb6\xc3\x9f"
                         "e"),
              "\"gr\xc3\xb6\xc3\x9f"
              "e\"");  // UTF-8 kept
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
    EXPECT_EQ(json_number(std::numeric_limits<double>::quiet_NaN()), "null");
    EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
    EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
    EXPECT_EQ(json_number(0.1), "0.1");
    EXPECT_EQ(json_number(1e-300), "1e-300");
}

TEST(JsonWriter, NestedObjectsAndArraysKeepInsertionOrder) {
    JsonValue summary = JsonValue::object();
    summary["scenario"] = "demo \"braking\"";
    summary["stopping_distance"] = 12.5;
    summary["wheel_lock"] = false;
    summary["steps"] = 42;
    summary["peak"]["roll"] = 0.25;
    summary["peak"]["time"] = std::numeric_limits<double>::quiet_NaN();
    summary["frames"].push_back(1);
    summary["frames"].push_back(JsonValue::array({2.5, "x", nullptr}));
    summary["empty"] = JsonValue::object();

    EXPECT_EQ(summary.dump(-1),
              "{\"scenario\": \"demo \\\"braking\\\"\", \"stopping_distance\": 12.5, "
              "\"wheel_lock\": false, \"steps\": 42, \"peak\": {\"roll\": 0.25, \"time\": null}, "
              "\"frames\": [1, [2.5, \"x\", null]], \"empty\": {}}");
    EXPECT_EQ(summary.size(), 7u);
}

TEST(JsonWriter, PrettyOutputIndentsEachLevel) {
    JsonValue v;
    v["a"]["b"] = 1;
    v["c"] = JsonValue::array({true});
    EXPECT_EQ(v.dump(2), "{\n  \"a\": {\n    \"b\": 1\n  },\n  \"c\": [\n    true\n  ]\n}");
}

TEST(JsonWriter, AssigningAnExistingKeyReplacesIt) {
    JsonValue v;
    v["x"] = 1;
    v["x"] = 2;
    EXPECT_EQ(v.dump(-1), "{\"x\": 2}");
}

TEST(JsonWriter, LargeUnsignedIntegersStayExact) {
    JsonValue v;
    v["seed"] = 9'007'199'254'740'993ULL;  // 2^53 + 1, not a double
    EXPECT_EQ(v.dump(-1), "{\"seed\": 9007199254740993}");
}

TEST(JsonWriter, MemberOfANonObjectIsAnError) {
    JsonValue v = 3.0;
    EXPECT_THROW(v["x"], IoError);
    EXPECT_THROW(v.push_back(1), IoError);
}

TEST(JsonWriter, WritesFileWithTrailingNewline) {
    const auto file = std::filesystem::temp_directory_path() /
                      ("cargodyn_json_test_" + std::to_string(::getpid()) + ".json");
    JsonValue v;
    v["ok"] = true;
    write_json_file(file, v);
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "{\n  \"ok\": true\n}\n");
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace cargodyn::io
