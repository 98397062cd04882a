// Typed, validated reading of one TOML table: every value is checked for type and range, every
// key not asked for is reported as unknown, and each error names file, line, key, the expected
// value and the value found (house-style B.8).
#pragma once

#include "cargodyn/core/model_parameter.hpp"

#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cargodyn::scenario {

/// Allowed interval of a number; `unit` is printed in messages ("m", "kg/m^3").
struct Range {
    double min = -1e300;
    double max = 1e300;
    bool min_open = false;  ///< true: value must be > min (not >=)
    bool max_open = false;  ///< true: value must be < max
    const char* unit = "";

    static Range positive(const char* unit = "") { return {0.0, 1e300, true, false, unit}; }
    static Range non_negative(const char* unit = "") { return {0.0, 1e300, false, false, unit}; }
    static Range closed(double a, double b, const char* unit = "") { return {a, b, false, false, unit}; }
    static Range any(const char* unit = "") { return {-1e300, 1e300, false, false, unit}; }
    bool contains(double x) const;
    std::string describe() const;
};

/// Reads the keys of one table. Call finish() after the last read to reject unknown keys.
class TableReader {
public:
    /// `file` is the scenario path (for messages and for resolving relative paths); `name` the
    /// dotted table name ("cargo.granular").
    TableReader(const toml::table& table, std::filesystem::path file, std::string name);

    bool has(const std::string& key) const;
    double number(const std::string& key, Range range);
    double number(const std::string& key, double fallback, Range range);
    std::optional<double> optional_number(const std::string& key, Range range);
    long long integer(const std::string& key, long long min, long long max);
    long long integer(const std::string& key, long long fallback, long long min, long long max);
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key);
    std::string string(const std::string& key, const std::string& fallback);
    /// A string that must be one of `allowed`; the error lists them.
    std::string keyword(const std::string& key, const std::vector<std::string>& allowed);
    std::string keyword(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed);
    /// A file path, resolved relative to the scenario file's folder.
    std::filesystem::path path(const std::string& key);
    std::optional<std::filesystem::path> optional_path(const std::string& key);
    /// Array of three numbers.
    std::array<double, 3> vector3(const std::string& key, std::array<double, 3> fallback,
                                  Range range);
    /// A sub-table; std::nullopt when absent. Marks the key as used.
    std::optional<TableReader> table(const std::string& key);

    /// Throw ScenarioError for every key that was never read (unknown or misspelt keys).
    void finish() const;

    /// Throw ScenarioError for `key` (its line if present): "expected <expected>, found <found>".
    [[noreturn]] void fail(const std::string& key, const std::string& expected,
                           const std::string& found) const;
    /// Throw ScenarioError about the table as a whole.
    [[noreturn]] void fail_table(const std::string& message) const;

    const std::filesystem::path& file() const { return file_; }
    const std::string& name() const { return name_; }

private:
    const toml::node* node(const std::string& key);
    /// Throw for a required `key` that is absent; an unread key spelt like it is named instead.
    [[noreturn]] void fail_missing(const std::string& key, const std::string& expected) const;
    std::string where(const std::string& key) const;
    std::string qualified(const std::string& key) const;

    const toml::table* table_;
    std::filesystem::path file_;
    std::string name_;
    std::set<std::string> used_;
};

/// Read the numbers a model declares (NumberParameter, in its leaf header) into `out`: a required
/// one must be present, an optional one keeps out's value as its default.
template <class P, std::size_t N>
void read_parameters(TableReader& reader, const std::array<NumberParameter<P>, N>& declared,
                     P& out) {
    for (const NumberParameter<P>& d : declared) {
        const Range range{d.min, d.max, d.min_open, d.max_open, d.unit};
        out.*d.member = d.required ? reader.number(d.key, range)
                                   : reader.number(d.key, out.*d.member, range);
    }
}

/// The keys a model declares.
template <class P, std::size_t N>
std::vector<std::string> keys_of(const std::array<NumberParameter<P>, N>& declared) {
    std::vector<std::string> keys;
    for (const NumberParameter<P>& d : declared) keys.emplace_back(d.key);
    return keys;
}

/// Parse a TOML file; syntax errors become ScenarioError with file, line and column.
toml::table parse_toml_file(const std::filesystem::path& file);

/// Describe a node's type and value for messages ("string \"abc\"", "integer 3").
std::string describe_node(const toml::node& node);

}  // namespace cargodyn::scenario
