#include "io/csv_table.hpp"

#include <stdexcept>

#include "util/atomic_file.hpp"
#include "util/number_format.hpp"

namespace myofem::io {

CsvTable::CsvTable(std::vector<std::string> columns, char separator)
    : m_columns(std::move(columns)), m_separator(separator) {
  if (m_columns.empty()) throw std::logic_error("CsvTable: a table needs a column");
}

void CsvTable::separate() {
  if (m_row_cells == 0) m_row_start = m_rows.size();
  if (m_row_cells > 0) m_rows += m_separator;
  ++m_row_cells;
}

CsvTable& CsvTable::cell(double number) {
  separate();
  m_rows += format_number(number);
  return *this;
}

CsvTable& CsvTable::cell(long integer) {
  separate();
  m_rows += std::to_string(integer);
  return *this;
}

CsvTable& CsvTable::text(std::string_view word) {
  if (word.find_first_of(std::string{m_separator, '\n', '\r'}) != std::string_view::npos)
    throw std::logic_error("CsvTable: the cell '" + std::string(word) + "' holds a separator or a line break");
  separate();
  m_rows += word;
  return *this;
}

CsvTable& CsvTable::cells(const Eigen::Ref<const Eigen::VectorXd>& numbers) {
  for (Eigen::Index i = 0; i < numbers.size(); ++i) cell(numbers[i]);
  return *this;
}

void CsvTable::end_row() {
  if (m_row_cells != m_columns.size()) {
    const std::size_t got = m_row_cells;
    m_rows.resize(m_row_cells == 0 ? m_rows.size() : m_row_start);  // the table stays whole rows
    m_row_cells = 0;
    throw std::logic_error("CsvTable: a row of " + std::to_string(got) + " cells in a table of " +
                           std::to_string(m_columns.size()) + " columns");
  }
  m_rows += '\n';
  m_row_cells = 0;
  ++m_num_rows;
}

std::string CsvTable::text() const {
  std::string out;
  for (std::size_t i = 0; i < m_columns.size(); ++i) {
    if (i > 0) out += m_separator;
    out += m_columns[i];
  }
  out += '\n';
  // a row begun but not ended is not part of the table
  out.append(m_rows, 0, m_row_cells == 0 ? m_rows.size() : m_row_start);
  return out;
}

void CsvTable::write(std::ostream& out) const { out << text(); }

void CsvTable::write_file(const std::string& path) const {
  write_file_atomically(path, [&](std::ostream& out) { write(out); });
}

}  // namespace myofem::io
