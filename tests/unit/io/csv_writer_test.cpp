// CsvWriter: header with units in brackets, significant digits as asked, row checks.

#include "cargodyn/io/csv_writer.hpp"

#include "cargodyn/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace cargodyn::io {
namespace {

TEST(CsvWriter, HeaderNamesCarryUnitsInBrackets) {
    std::ostringstream out;
    CsvWriter csv(out,
                  {{"time", "s"}, {"force_tank_x", "N"}, {"torque_world_z", "N m"}, {"count", ""}});
    EXPECT_EQ(out.str(), "time [s],force_tank_x [N],torque_world_z [N m],count\n");
}

TEST(CsvWriter, RowsUseTheRequestedSignificantDigits) {
    std::ostringstream out;
    CsvWriter csv(out, {{"time", "s"}, {"x", "m"}}, 4);
    csv.write_row({0.001, 3.14159265358979});
    csv.write_row({12345678.0, -2.5e-12});
    EXPECT_EQ(out.str(), "time [s],x [m]\n0.001,3.142\n1.235e+07,-2.5e-12\n");
    EXPECT_EQ(csv.rows(), 2u);
}

TEST(CsvWriter, SeventeenDigitsRoundTripExactly) {
    std::ostringstream out;
    CsvWriter csv(out, {{"x", "m"}}, 17);
    const double x = 0.1 + 0.2;
    csv.write_row({x});
    const std::string text = out.str();
    const double back = std::stod(text.substr(text.find('\n') + 1));
    EXPECT_EQ(back, x);
}

TEST(CsvWriter, NonFiniteValuesAreWrittenAsNanAndInf) {
    std::ostringstream out;
    CsvWriter csv(out, {{"a", ""}, {"b", ""}, {"c", ""}});
    csv.write_row({std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()});
    EXPECT_EQ(out.str(), "a,b,c\nnan,inf,-inf\n");
}

TEST(CsvWriter, RowOfWrongLengthIsRejected) {
    std::ostringstream out;
    CsvWriter csv(out, {{"time", "s"}, {"x", "m"}}, 6, "timeseries.csv");
    try {
        csv.write_row({1.0});
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_STREQ(e.what(), "timeseries.csv: row 1: expected 2 values, found 1");
    }
}

TEST(CsvWriter, ColumnNameWithCommaIsRejected) {
    std::ostringstream out;
    EXPECT_THROW(CsvWriter(out, {{"a,b", "m"}}), IoError);
    EXPECT_THROW(CsvWriter(out, {{"a", "m]"}}), IoError);
    EXPECT_THROW(CsvWriter(out, {}), IoError);
}

TEST(CsvWriter, WritesAFileItOwns) {
    const auto file = std::filesystem::temp_directory_path() /
                      ("cargodyn_csv_test_" + std::to_string(::getpid()) + ".csv");
    {
        CsvWriter csv(file, {{"time", "s"}, {"kinetic_energy", "J"}}, 6);
        csv.write_row({0.5, 1.25});
    }
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "time [s],kinetic_energy [J]\n0.5,1.25\n");
    std::filesystem::remove(file);
}

TEST(CsvWriter, UnwritableFileNamesThePath) {
    const std::filesystem::path file = "/nonexistent-folder-cargodyn/out.csv";
    try {
        CsvWriter csv(file, {{"time", "s"}});
        FAIL() << "no IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace cargodyn::io
