// CSV output with units in the header; see csv_writer.hpp.

#include "cargodyn/io/csv_writer.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>

namespace cargodyn::io {
namespace {

/// Characters that would need CSV quoting; column names are program-chosen, so refuse them.
bool is_plain_cell(const std::string& s) { return s.find_first_of(",\"\n\r") == std::string::npos; }

}  // namespace

std::string csv_header_cell(const CsvColumn& column) {
    return column.unit.empty() ? column.name : fmt::format("{} [{}]", column.name, column.unit);
}

CsvWriter::CsvWriter(std::ostream& out, std::vector<CsvColumn> columns, int precision,
                     std::string label)
    : out_(&out), columns_(std::move(columns)), precision_(precision), label_(std::move(label)) {
    write_header();
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<CsvColumn> columns,
                     int precision)
    : file_(std::make_unique<std::ofstream>(file, std::ios::binary | std::ios::trunc)),
      out_(file_.get()),
      columns_(std::move(columns)),
      precision_(precision),
      label_(file.string()) {
    if (!*file_) throw IoError(fmt::format("{}: cannot create the CSV file", label_));
    write_header();
}

void CsvWriter::write_header() {
    if (columns_.empty()) throw IoError(fmt::format("{}: a CSV table needs a column", label_));
    if (precision_ < 1 || precision_ > 17)
        throw IoError(
            fmt::format("{}: CSV precision must be 1 to 17 digits, found {}", label_, precision_));

    std::string header;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        const CsvColumn& c = columns_[i];
        if (c.name.empty() || !is_plain_cell(c.name) || !is_plain_cell(c.unit) ||
            c.unit.find_first_of("[]") != std::string::npos)
            throw IoError(
                fmt::format("{}: column {}: expected a name and unit without comma, "
                            "quote, bracket or newline, found '{}'",
                            label_, i, csv_header_cell(c)));
        if (i) header += ',';
        header += csv_header_cell(c);
    }
    header += '\n';
    out_->write(header.data(), static_cast<std::streamsize>(header.size()));
    check_stream();
}

void CsvWriter::write_row(std::span<const double> values) {
    if (values.size() != columns_.size())
        throw IoError(fmt::format("{}: row {}: expected {} values, found {}", label_, rows_ + 1,
                                  columns_.size(), values.size()));

    line_.clear();
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) line_ += ',';
        const double v = values[i];
        if (std::isnan(v))
            line_ += "nan";
        else if (std::isinf(v))
            line_ += v > 0 ? "inf" : "-inf";
        else
            fmt::format_to(std::back_inserter(line_), "{:.{}g}", v, precision_);
    }
    line_ += '\n';
    out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
    check_stream();
    ++rows_;
}

void CsvWriter::flush() {
    out_->flush();
    check_stream();
}

void CsvWriter::check_stream() const {
    if (!*out_) throw IoError(fmt::format("{}: writing the CSV file failed", label_));
}

}  // namespace cargodyn::io
