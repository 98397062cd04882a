// JSON serialisation for summary.json; see json_writer.hpp. RFC 8259 for escaping.

#include "cargodyn/io/json_writer.hpp"

#include "cargodyn/core/error.hpp"
#include "cargodyn/io/run_directory.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>

namespace cargodyn::io {

std::string json_quote(std::string_view s) {
    std::string out;
    out.reserve(s.size() + 2);
    out += '"';
    for (const char c : s) {
        // RFC 8259 section 7: quote, backslash and control characters must be escaped
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20)
                    out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
                else
                    out += c;
        }
    }
    out += '"';
    return out;
}

std::string json_number(double x) {
    if (!std::isfinite(x)) return "null";
    return fmt::format("{}", x);
}

JsonValue& JsonValue::operator[](std::string_view key) {
    if (is_null()) value_ = Object{};
    Object* object = std::get_if<Object>(&value_);
    if (!object)
        throw IoError(fmt::format("JSON: member '{}' asked of a value that is not an object", key));
    for (auto& [k, v] : *object)
        if (k == key) return v;
    object->emplace_back(std::string(key), JsonValue());
    return object->back().second;
}

void JsonValue::push_back(JsonValue item) {
    if (is_null()) value_ = Array{};
    Array* array = std::get_if<Array>(&value_);
    if (!array) throw IoError("JSON: push_back on a value that is not an array");
    array->push_back(std::move(item));
}

std::size_t JsonValue::size() const {
    if (const Array* a = std::get_if<Array>(&value_)) return a->size();
    if (const Object* o = std::get_if<Object>(&value_)) return o->size();
    return 0;
}

std::string JsonValue::dump(int indent) const {
    std::string out;
    dump_to(out, indent, 0);
    return out;
}

void JsonValue::dump_to(std::string& out, int indent, int depth) const {
    const auto newline = [&](int level) {
        if (indent < 0) return;
        out += '\n';
        out.append(static_cast<std::size_t>(indent * level), ' ');
    };

    if (is_null())
        out += "null";
    else if (const bool* b = std::get_if<bool>(&value_))
        out += *b ? "true" : "false";
    else if (const long long* i = std::get_if<long long>(&value_))
        out += fmt::format("{}", *i);
    else if (const double* x = std::get_if<double>(&value_))
        out += json_number(*x);
    else if (const std::string* s = std::get_if<std::string>(&value_))
        out += json_quote(*s);
    else if (const Array* a = std::get_if<Array>(&value_)) {
        out += '[';
        for (std::size_t k = 0; k < a->size(); ++k) {
            if (k) out += indent < 0 ? ", " : ",";
            newline(depth + 1);
            (*a)[k].dump_to(out, indent, depth + 1);
        }
        if (!a->empty()) newline(depth);
        out += ']';
    } else if (const Object* o = std::get_if<Object>(&value_)) {
        out += '{';
        for (std::size_t k = 0; k < o->size(); ++k) {
            if (k) out += indent < 0 ? ", " : ",";
            newline(depth + 1);
            out += json_quote((*o)[k].first);
            out += ": ";
            (*o)[k].second.dump_to(out, indent, depth + 1);
        }
        if (!o->empty()) newline(depth);
        out += '}';
    }
}

void write_json_file(const std::filesystem::path& file, const JsonValue& value) {
    const std::string text = value.dump(2) + "\n";
    write_file_atomically(file, [&](std::ostream& out) {
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
    });
}

}  // namespace cargodyn::io
