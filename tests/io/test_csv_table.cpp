// The commands' one table writer: its text against printf's %.12g (the
// format the CSV contract has always had), whole rows only, and the file
// written whole or not at all.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "io/csv_table.hpp"
#include "util/errors.hpp"

namespace {

namespace fs = std::filesystem;
using myofem::io::CsvTable;

std::string printf_g12(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.12g", value);
  return text;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CsvTable, HeaderThenRowsOfPrintfNumbers) {
  CsvTable table({"time_s", "force_dyn", "mode"});
  const double values[][2] = {{0.0, -277000.5}, {1.0 / 3.0, 1e-8}, {0.1 + 0.2, 6.02214076e23}};
  long mode = 1;
  for (const auto& row : values) table.cell(row[0]).cell(row[1]).cell(mode++).end_row();
  std::string expected = "time_s,force_dyn,mode\n";
  mode = 1;
  for (const auto& row : values)
    expected += printf_g12(row[0]) + "," + printf_g12(row[1]) + "," + std::to_string(mode++) + "\n";
  EXPECT_EQ(table.text(), expected);
  EXPECT_EQ(table.num_rows(), 3u);
}

TEST(CsvTable, SpaceSeparatedListingAndVectorCells) {
  CsvTable table({"ux", "uy", "uz"}, ' ');
  table.cells(Eigen::Vector3d(1.5, -2.0, 0.125)).end_row();
  EXPECT_EQ(table.text(), "ux uy uz\n1.5 -2 0.125\n");
}

TEST(CsvTable, TextCellsAreWrittenAsGivenButNeverSplitARow) {
  CsvTable table({"name", "value"});
  table.text("nan").cell(2.0).end_row();
  EXPECT_EQ(table.text(), "name,value\nnan,2\n");
  EXPECT_THROW(table.text("a,b"), std::logic_error);
  EXPECT_THROW(table.text("a\nb"), std::logic_error);
}

TEST(CsvTable, ARowOfTheWrongWidthIsRefusedAndLeavesTheTableWhole) {
  CsvTable table({"a", "b"});
  table.cell(1.0).cell(2.0).end_row();
  table.cell(3.0);
  EXPECT_THROW(table.end_row(), std::logic_error);
  EXPECT_EQ(table.text(), "a,b\n1,2\n");
  table.cell(4.0).cell(5.0).cell(6.0);
  EXPECT_THROW(table.end_row(), std::logic_error);
  EXPECT_EQ(table.num_rows(), 1u);
  table.cell(7.0).cell(8.0).end_row();
  EXPECT_EQ(table.text(), "a,b\n1,2\n7,8\n");
}

TEST(CsvTable, ARowBegunButNotEndedIsNotWritten) {
  // what a failing simulation leaves: the rows so far, not a half row
  CsvTable table({"a", "b"});
  table.cell(1.0).cell(2.0).end_row();
  table.cell(3.0);
  EXPECT_EQ(table.text(), "a,b\n1,2\n");
}

TEST(CsvTable, WritesTheFileWholeAndNamesAPathItCannotWrite) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("myofem_csv_table_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CsvTable table({"x"});
  table.cell(0.5).end_row();
  table.write_file((dir / "t.csv").string());
  EXPECT_EQ(read_file(dir / "t.csv"), "x\n0.5\n");
  const std::string bad = (dir / "missing" / "t.csv").string();
  try {
    table.write_file(bad);
    FAIL() << "wrote into a missing directory";
  } catch (const myofem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(bad));
  fs::remove_all(dir);
}

TEST(CsvTable, NeedsAColumn) { EXPECT_THROW(CsvTable({}), std::logic_error); }

}  // namespace
