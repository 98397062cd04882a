// A small JSON document model and writer for summary.json: objects keep their insertion order,
// strings are escaped per RFC 8259, and non-finite numbers are written as null (JSON has none).
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace cargodyn::io {

/// One JSON value: null, boolean, number (integer or double), string, array or object.
class JsonValue {
  public:
    using Array = std::vector<JsonValue>;
    using Object = std::vector<std::pair<std::string, JsonValue>>;  ///< in insertion order

    JsonValue() = default;  ///< null
    JsonValue(std::nullptr_t) {}
    JsonValue(bool b) : value_(b) {}
    JsonValue(double x) : value_(x) {}
    JsonValue(int i) : value_(static_cast<long long>(i)) {}
    JsonValue(long i) : value_(static_cast<long long>(i)) {}
    JsonValue(long long i) : value_(i) {}
    JsonValue(unsigned i) : value_(static_cast<long long>(i)) {}
    JsonValue(unsigned long i) : JsonValue(static_cast<unsigned long long>(i)) {}
    /// Kept exact up to 2^63 - 1; larger values become the nearest double.
    JsonValue(unsigned long long i) {
        if (i <= static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
            value_ = static_cast<long long>(i);
        else
            value_ = static_cast<double>(i);
    }
    JsonValue(const char* s) : value_(std::string(s)) {}
    JsonValue(std::string s) : value_(std::move(s)) {}
    JsonValue(std::string_view s) : value_(std::string(s)) {}
    JsonValue(Array a) : value_(std::move(a)) {}
    JsonValue(Object o) : value_(std::move(o)) {}

    /// An empty object.
    static JsonValue object() { return JsonValue(Object{}); }
    /// An array of the given values.
    static JsonValue array(std::initializer_list<JsonValue> items = {}) {
        return JsonValue(Array(items));
    }

    bool is_null() const { return std::holds_alternative<std::monostate>(value_); }
    bool is_object() const { return std::holds_alternative<Object>(value_); }
    bool is_array() const { return std::holds_alternative<Array>(value_); }

    /// Member `key` of an object, inserted as null if absent; a null value becomes an object
    /// first. Throws IoError on any other type.
    JsonValue& operator[](std::string_view key);
    /// Append to an array; a null value becomes an array first. Throws IoError otherwise.
    void push_back(JsonValue item);
    /// Members of an object or items of an array (0 for other values).
    std::size_t size() const;

    /// Serialise: `indent` spaces per level with one member per line, or one line when < 0.
    std::string dump(int indent = 2) const;

  private:
    void dump_to(std::string& out, int indent, int depth) const;

    std::variant<std::monostate, bool, long long, double, std::string, Array, Object> value_;
};

/// A string as a JSON string literal, quotes included ("a\"b" -> "\"a\\\"b\"").
std::string json_quote(std::string_view s);

/// A number as JSON: shortest round-trip form, or null when not finite.
std::string json_number(double x);

/// Write `value` (pretty, 2-space indent, trailing newline) to `file` under a temporary name,
/// then rename it into place. Throws IoError naming the file.
void write_json_file(const std::filesystem::path& file, const JsonValue& value);

}  // namespace cargodyn::io
