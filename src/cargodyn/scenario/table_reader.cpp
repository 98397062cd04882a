#include "cargodyn/scenario/table_reader.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cargodyn::scenario {

bool Range::contains(double x) const {
    if (!std::isfinite(x)) return false;
    if (min_open ? !(x > min) : !(x >= min)) return false;
    if (max_open ? !(x < max) : !(x <= max)) return false;
    return true;
}

std::string Range::describe() const {
    const std::string u = unit[0] ? fmt::format(" [{}]", unit) : std::string();
    const bool has_min = min > -1e299, has_max = max < 1e299;
    if (has_min && has_max)
        return fmt::format("a number in {}{}, {}{}{}", min_open ? "(" : "[", min, max,
                           max_open ? ")" : "]", u);
    if (has_min) return fmt::format("a number {} {}{}", min_open ? ">" : ">=", min, u);
    if (has_max) return fmt::format("a number {} {}{}", max_open ? "<" : "<=", max, u);
    return "a finite number" + u;
}

TableReader::TableReader(const toml::table& table, std::filesystem::path file, std::string name)
    : table_(&table), file_(std::move(file)), name_(std::move(name)) {}

bool TableReader::has(const std::string& key) const { return table_->contains(key); }

const toml::node* TableReader::node(const std::string& key) {
    used_.insert(key);
    return table_->get(key);
}

std::string TableReader::qualified(const std::string& key) const {
    return name_.empty() ? key : name_ + "." + key;
}

namespace {
/// "file:line"; a node set by an override (Python's Scenario.set, a study's variant) has no line.
std::string location(const std::filesystem::path& file, toml::source_index line) {
    return line > 0 ? fmt::format("{}:{}", file.string(), line) : fmt::format("{} (as overridden)", file.string());
}
}  // namespace

std::string TableReader::where(const std::string& key) const {
    const toml::node* n = table_->get(key);
    return location(file_, n ? n->source().begin.line : table_->source().begin.line);
}

void TableReader::fail(const std::string& key, const std::string& expected,
                       const std::string& found) const {
    throw ScenarioError(fmt::format("{}: key '{}': expected {}, found {}", where(key),
                                    qualified(key), expected, found));
}

void TableReader::fail_table(const std::string& message) const {
    throw ScenarioError(fmt::format("{}: table [{}]: {}", location(file_, table_->source().begin.line), name_,
                                    message));
}

namespace {

/// Levenshtein distance, for "did you mean" hints on misspelt keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

/// Two keys are alike when at most two letters differ (one for very short keys).
bool alike(const std::string& a, const std::string& b) {
    const std::size_t limit = std::min(a.size(), b.size()) <= 3 ? 1 : 2;
    return edit_distance(a, b) <= limit;
}

}  // namespace

void TableReader::fail_missing(const std::string& key, const std::string& expected) const {
    // a key that was never read and is spelt like the missing one is most likely a typo of it
    for (const auto& [k, v] : *table_) {
        const std::string present(k.str());
        if (used_.count(present) || !alike(present, key)) continue;
        throw ScenarioError(fmt::format("{}: unknown key '{}' in [{}] (did you mean '{}'?)",
                                        location(file_, v.source().begin.line), qualified(present),
                                        name_.empty() ? "top level" : name_, key));
    }
    fail(key, expected, "nothing (the key is required)");
}

std::string describe_node(const toml::node& n) {
    std::ostringstream s;
    switch (n.type()) {
        case toml::node_type::string: s << "string \"" << *n.value<std::string>() << "\""; break;
        case toml::node_type::integer: s << "integer " << *n.value<long long>(); break;
        case toml::node_type::floating_point: s << "number " << *n.value<double>(); break;
        case toml::node_type::boolean: s << "boolean " << (*n.value<bool>() ? "true" : "false"); break;
        case toml::node_type::table: s << "a table"; break;
        case toml::node_type::array: s << "an array"; break;
        default: s << "a date/time"; break;
    }
    return s.str();
}

std::optional<double> TableReader::optional_number(const std::string& key, Range range) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    std::optional<double> value;
    if (n->is_floating_point()) value = *n->value<double>();
    if (n->is_integer()) value = static_cast<double>(*n->value<long long>());
    if (!value) fail(key, range.describe(), describe_node(*n));
    if (!range.contains(*value)) fail(key, range.describe(), fmt::format("{}", *value));
    return value;
}

double TableReader::number(const std::string& key, Range range) {
    if (!has(key)) fail_missing(key, range.describe());
    return *optional_number(key, range);
}

double TableReader::number(const std::string& key, double fallback, Range range) {
    return optional_number(key, range).value_or(fallback);
}

long long TableReader::integer(const std::string& key, long long min, long long max) {
    const std::string expected = fmt::format("an integer in [{}, {}]", min, max);
    const toml::node* n = node(key);
    if (!n) fail_missing(key, expected);
    if (!n->is_integer()) fail(key, expected, describe_node(*n));
    const long long v = *n->value<long long>();
    if (v < min || v > max) fail(key, expected, fmt::format("{}", v));
    return v;
}

long long TableReader::integer(const std::string& key, long long fallback, long long min,
                               long long max) {
    if (!has(key)) {
        used_.insert(key);
        return fallback;
    }
    return integer(key, min, max);
}

bool TableReader::boolean(const std::string& key, bool fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, "true or false", describe_node(*n));
    return *n->value<bool>();
}

std::string TableReader::string(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) fail_missing(key, "a string");
    if (!n->is_string()) fail(key, "a string", describe_node(*n));
    return *n->value<std::string>();
}

std::string TableReader::string(const std::string& key, const std::string& fallback) {
    if (!has(key)) {
        used_.insert(key);
        return fallback;
    }
    return string(key);
}

static std::string one_of(const std::vector<std::string>& allowed) {
    std::string s = "one of";
    for (std::size_t i = 0; i < allowed.size(); ++i)
        s += fmt::format("{} \"{}\"", i ? "," : "", allowed[i]);
    return s;
}

std::string TableReader::keyword(const std::string& key, const std::vector<std::string>& allowed) {
    const toml::node* n = node(key);
    if (!n) fail_missing(key, one_of(allowed));
    if (!n->is_string()) fail(key, one_of(allowed), describe_node(*n));
    const std::string v = *n->value<std::string>();
    for (const auto& a : allowed)
        if (a == v) return v;
    fail(key, one_of(allowed), describe_node(*n));
}

std::string TableReader::keyword(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) {
    if (!has(key)) {
        used_.insert(key);
        return fallback;
    }
    return keyword(key, allowed);
}

std::optional<std::filesystem::path> TableReader::optional_path(const std::string& key) {
    if (!has(key)) {
        used_.insert(key);
        return std::nullopt;
    }
    std::filesystem::path p = string(key);
    if (p.is_relative()) p = file_.parent_path() / p;
    return p.lexically_normal();
}

std::filesystem::path TableReader::path(const std::string& key) {
    if (!has(key)) fail_missing(key, "a file path");
    return *optional_path(key);
}

std::array<double, 3> TableReader::vector3(const std::string& key, std::array<double, 3> fallback,
                                           Range range) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    const std::string expected = "an array of three numbers, each " + range.describe();
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(key, expected, describe_node(*n));
    std::array<double, 3> out{};
    for (std::size_t i = 0; i < 3; ++i) {
        const toml::node& e = *a->get(i);
        if (e.is_floating_point()) out[i] = *e.value<double>();
        else if (e.is_integer()) out[i] = static_cast<double>(*e.value<long long>());
        else fail(key, expected, describe_node(e));
        if (!range.contains(out[i])) fail(key, expected, fmt::format("{}", out[i]));
    }
    return out;
}

std::optional<TableReader> TableReader::table(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (!n->is_table()) fail(key, "a table", describe_node(*n));
    return TableReader(*n->as_table(), file_, qualified(key));
}

void TableReader::finish() const {
    for (const auto& [k, v] : *table_) {
        const std::string key(k.str());
        if (used_.count(key)) continue;
        std::string hint = "misspelt, or not valid here";
        for (const auto& known : used_)
            if (alike(key, known)) hint = fmt::format("did you mean '{}'?", known);
        throw ScenarioError(fmt::format("{}: unknown key '{}' in [{}] ({})", location(file_, v.source().begin.line),
                                        qualified(key),
                                        name_.empty() ? "top level" : name_, hint));
    }
}

toml::table parse_toml_file(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file))
        throw ScenarioError(fmt::format("{}: file not found", file.string()));
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw ScenarioError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(),
                                        e.source().begin.line, e.source().begin.column,
                                        e.description()));
    }
}

}  // namespace cargodyn::scenario
