#pragma once
/// @file csv_table.hpp
/// A table of numbers as text: a header line of column names, then one line
/// per row, cells joined by a separator (',' for a CSV file, ' ' for a
/// listing on a terminal). Numbers are written by format_number (12
/// significant digits, the "C" locale), integers as integers. The table is
/// built in memory and written whole (util/atomic_file), so a file holds
/// every row or does not exist, and rows kept so far can still be written
/// when the computation behind them fails.

#include <Eigen/Core>

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace myofem::io {

class CsvTable {
 public:
  /// @param[in] columns the header's names, one per cell of every row (at least one)
  /// @param[in] separator between cells and between the header's names
  explicit CsvTable(std::vector<std::string> columns, char separator = ',');

  /// Cells of the row being written, left to right.
  CsvTable& cell(double number);
  CsvTable& cell(long integer);
  CsvTable& cell(int integer) { return cell(static_cast<long>(integer)); }
  /// A cell written as given (a word such as "nan"); must not hold the separator or a line break.
  CsvTable& text(std::string_view word);
  /// One number cell per entry.
  CsvTable& cells(const Eigen::Ref<const Eigen::VectorXd>& numbers);
  /// Ends the row. Throws std::logic_error when it has not one cell per column.
  void end_row();

  const std::vector<std::string>& columns() const { return m_columns; }
  std::size_t num_rows() const { return m_num_rows; }
  /// The header line and the finished rows, each ending in '\n'.
  std::string text() const;
  /// The same to a stream.
  void write(std::ostream& out) const;
  /// The same to a file, atomically. Throws InputError naming `path` when it cannot be written.
  void write_file(const std::string& path) const;

 private:
  void separate();

  std::vector<std::string> m_columns;
  char m_separator;
  std::string m_rows;          ///< finished rows
  std::size_t m_num_rows = 0;
  std::size_t m_row_cells = 0;  ///< cells in the row being written
  std::size_t m_row_start = 0;  ///< where it starts in m_rows
};

}  // namespace myofem::io
