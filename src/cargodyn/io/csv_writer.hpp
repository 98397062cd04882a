// Comma-separated tables with the unit of each column in its header ("time [s],force_x [N]"),
// as timeseries.csv is written: one row per sample, numbers with a chosen count of digits.
#pragma once

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cargodyn::io {

/// One column of a CSV table.
struct CsvColumn {
    std::string name;  ///< snake_case name, no comma, quote or newline ("force_tank_x")
    std::string unit;  ///< SI unit as printed in brackets ("N", "N m", "m/s^2"); empty for none
};

/// Header cell of a column: "name [unit]", or "name" without a unit.
std::string csv_header_cell(const CsvColumn& column);

/// Writes a header line, then rows of numbers, to a stream or a file it owns. Numbers are
/// written with `precision` significant digits (shortest form, as "%.*g"); non-finite values
/// as "nan", "inf", "-inf". Throws IoError on a bad column name, a row of the wrong length, or
/// a failed write.
class CsvWriter {
  public:
    /// Writes to `out`, which must outlive the writer; `label` names it in messages.
    CsvWriter(std::ostream& out, std::vector<CsvColumn> columns, int precision = 10,
              std::string label = "<stream>");
    /// Creates (truncates) `file` and writes to it.
    CsvWriter(const std::filesystem::path& file, std::vector<CsvColumn> columns,
              int precision = 10);

    /// Append one row; `values.size()` must equal the number of columns.
    void write_row(std::span<const double> values);
    void write_row(std::initializer_list<double> values) {
        write_row(std::span<const double>(values.begin(), values.size()));
    }
    /// Flush buffered rows to the stream or file.
    void flush();

    const std::vector<CsvColumn>& columns() const { return columns_; }
    int precision() const { return precision_; }
    std::size_t rows() const { return rows_; }  ///< data rows written so far

  private:
    void write_header();
    void check_stream() const;

    std::unique_ptr<std::ofstream> file_;
    std::ostream* out_;
    std::vector<CsvColumn> columns_;
    int precision_;
    std::string label_;
    std::size_t rows_ = 0;
    std::string line_;  ///< reused row buffer
};

}  // namespace cargodyn::io
