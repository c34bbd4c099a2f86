// Reading CSV tables, and the messages for bad ones.
#include "thicket/analysis/csv_table.hpp"

#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "thicket/analysis/errors.hpp"

namespace thicket::analysis {
namespace {

CsvTable parse(const std::string& text) {
  std::istringstream input(text);
  return CsvTable::parse(input, "data.csv");
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const DataError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CsvTable, ReadsColumnsByName) {
  const CsvTable table = parse("\xEF\xBB\xBF# a sweep\nphi, eta_s ,label\r\n\n0.5, 12.5 ,run-a\r\n# comment\n+0.55,1e2,run-b\n");
  EXPECT_EQ(table.column_names(), (std::vector<std::string>{"phi", "eta_s", "label"}));
  EXPECT_EQ(table.row_count(), 2u);
  EXPECT_EQ(table.numbers("phi"), (std::vector<double>{0.5, 0.55}));
  EXPECT_EQ(table.numbers("eta_s"), (std::vector<double>{12.5, 100.0}));
  EXPECT_TRUE(table.has_column("label"));  // text columns are fine as long as no fit reads them
}

TEST(CsvTable, ANonNumberIsNamedByFileLineAndColumn) {
  const CsvTable table = parse("phi,eta_s\n0.5,12\n0.55,  abc\n");
  EXPECT_EQ(error_of([&] { (void)table.numbers("eta_s"); }),
            "data.csv:3:8: column 'eta_s': expected a finite number, got 'abc'");
}

TEST(CsvTable, NonFiniteAndPartlyNumericCellsAreRefused) {
  const CsvTable table = parse("x,y,z\nnan,1.5x,\n");
  EXPECT_EQ(error_of([&] { (void)table.numbers("x"); }), "data.csv:2:1: column 'x': expected a finite number, got 'nan'");
  EXPECT_EQ(error_of([&] { (void)table.numbers("y"); }), "data.csv:2:5: column 'y': expected a finite number, got '1.5x'");
  EXPECT_EQ(error_of([&] { (void)table.numbers("z"); }), "data.csv:2:10: column 'z': expected a finite number, got ''");
}

TEST(CsvTable, AMissingColumnListsTheColumnsThereAre) {
  const CsvTable table = parse("phi,eta\n0.5,12\n");
  EXPECT_EQ(error_of([&] { (void)table.numbers("eta_s"); }), "data.csv: no column 'eta_s' (the columns are: phi, eta)");
}

TEST(CsvTable, RowsWithTheWrongNumberOfFieldsAreRefused) {
  EXPECT_EQ(error_of([] { (void)parse("phi,eta_s\n0.5,12\n0.55\n"); }),
            "data.csv:3: expected 2 fields (phi, eta_s), got 1");
}

TEST(CsvTable, BadHeadersAreRefused) {
  EXPECT_EQ(error_of([] { (void)parse("phi,phi\n"); }), "data.csv:1:5: header: column 'phi' appears twice");
  EXPECT_EQ(error_of([] { (void)parse("phi,,err\n"); }), "data.csv:1:5: header: expected a column name, got an empty field");
  EXPECT_EQ(error_of([] { (void)parse("# only a comment\n"); }), "data.csv: expected a header line of column names, got no lines");
}

TEST(CsvTable, PositiveNumbersRefuseZeroWithItsPlace) {
  const CsvTable table = parse("phi,err\n0.5,0.1\n0.55,0\n");
  EXPECT_EQ(error_of([&] { (void)table.positive_numbers("err"); }), "data.csv:3:6: column 'err': expected a number > 0, got '0'");
  EXPECT_EQ(table.positive_numbers("phi"), (std::vector<double>{0.5, 0.55}));
}

TEST(CsvTable, AMissingFileIsNamed) {
  EXPECT_EQ(error_of([] { (void)CsvTable::read_file("/nonexistent/sweep.csv"); }),
            "/nonexistent/sweep.csv: cannot open the file");
}

}  // namespace
}  // namespace thicket::analysis
