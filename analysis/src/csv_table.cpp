#include "thicket/analysis/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <istream>
#include <string_view>
#include <utility>

#include "thicket/analysis/errors.hpp"

namespace thicket::analysis {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Splits one line at commas; each field is trimmed and keeps the 1-based column where its text starts.
template <typename Cell>
std::vector<Cell> split_fields(std::string_view line) {
  std::vector<Cell> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t first = start;
    std::size_t last = end;
    while (first < last && is_space(line[first])) ++first;
    while (last > first && is_space(line[last - 1])) --last;
    fields.push_back(Cell{std::string(line.substr(first, last - first)), first + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool skipped(std::string_view line) {
  const auto first = std::find_if_not(line.begin(), line.end(), is_space);
  return first == line.end() || *first == '#';
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

CsvTable CsvTable::read_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw DataError(path + ": cannot open the file");
  return parse(file, path);
}

CsvTable CsvTable::parse(std::istream& input, const std::string& source) {
  CsvTable table;
  table.source_ = source;
  std::string line;
  std::size_t line_number = 0;
  bool have_header = false;
  while (std::getline(input, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
    if (skipped(line)) continue;
    std::vector<Cell> cells = split_fields<Cell>(line);
    const std::string where = source + ":" + std::to_string(line_number);
    if (!have_header) {
      for (Cell& cell : cells) {
        if (cell.text.empty()) {
          throw DataError(where + ":" + std::to_string(cell.column) + ": header: expected a column name, got an empty field");
        }
        if (std::find(table.names_.begin(), table.names_.end(), cell.text) != table.names_.end()) {
          throw DataError(where + ":" + std::to_string(cell.column) + ": header: column '" + cell.text + "' appears twice");
        }
        table.names_.push_back(std::move(cell.text));
      }
      have_header = true;
      continue;
    }
    if (cells.size() != table.names_.size()) {
      throw DataError(where + ": expected " + std::to_string(table.names_.size()) + " fields (" + joined(table.names_) +
                      "), got " + std::to_string(cells.size()));
    }
    table.rows_.push_back(Row{line_number, std::move(cells)});
  }
  if (input.bad()) throw DataError(source + ": reading failed");
  if (!have_header) throw DataError(source + ": expected a header line of column names, got no lines");
  return table;
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::size_t CsvTable::index_of(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    throw DataError(source_ + ": no column '" + name + "' (the columns are: " + joined(names_) + ")");
  }
  return static_cast<std::size_t>(it - names_.begin());
}

CsvTable CsvTable::from_rows(std::string source, std::vector<std::string> names, std::vector<SourcedRow> rows) {
  CsvTable table;
  table.source_ = std::move(source);
  table.names_ = std::move(names);
  for (SourcedRow& sourced : rows) {
    if (sourced.cells.size() != table.names_.size()) {
      throw std::invalid_argument("CsvTable::from_rows: a row of another width");
    }
    Row row{sourced.line, {}, std::move(sourced.label), std::move(sourced.file), sourced.column};
    for (SourcedCell& cell : sourced.cells) {
      if (cell.line == 0) {  // a value the row lacks is reported where the row is
        row.cells.push_back(Cell{std::move(cell.text), row.column, row.file, row.line});
      } else {
        row.cells.push_back(Cell{std::move(cell.text), cell.column, std::move(cell.file), cell.line});
      }
    }
    table.rows_.push_back(std::move(row));
  }
  return table;
}

std::string CsvTable::location(const Row& row, std::size_t column_index) const {
  const Cell& cell = row.cells[column_index];
  const std::string& file = !cell.file.empty() ? cell.file : !row.file.empty() ? row.file : source_;
  const std::size_t line = cell.line != 0 ? cell.line : row.line;
  std::string where = file + ":" + std::to_string(line) + ":" + std::to_string(cell.column) + ": column '" +
                      names_[column_index] + "'";
  return row.label.empty() ? where : where + " of " + row.label;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t index = index_of(name);
  std::vector<double> values;
  values.reserve(rows_.size());
  for (const Row& row : rows_) {
    const std::string& text = row.cells[index].text;
    // from_chars takes no leading '+', which people do write.
    const std::size_t skip = text.starts_with('+') ? 1 : 0;
    double value = 0.0;
    const auto [end, status] = std::from_chars(text.data() + skip, text.data() + text.size(), value);
    if (text.empty() || status != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
      const bool lacked = text.empty() && !row.label.empty();  // not in the point's set or summary
      throw DataError(location(row, index) + ": expected a finite number, got " +
                      (lacked ? std::string("no value") : "'" + text + "'"));
    }
    values.push_back(value);
  }
  return values;
}

template <typename Accept>
std::vector<double> CsvTable::numbers_that(const std::string& name, Accept accept, const std::string& expected) const {
  std::vector<double> values = numbers(name);
  const std::size_t index = index_of(name);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!accept(values[i])) {
      throw DataError(location(rows_[i], index) + ": expected " + expected + ", got '" + rows_[i].cells[index].text +
                      "'");
    }
  }
  return values;
}

std::vector<double> CsvTable::positive_numbers(const std::string& name) const {
  return numbers_that(name, [](double value) { return value > 0.0; }, "a number > 0");
}

std::vector<double> CsvTable::non_negative_numbers(const std::string& name) const {
  return numbers_that(name, [](double value) { return value >= 0.0; }, "a number >= 0");
}

std::vector<double> CsvTable::volume_fractions(const std::string& name) const {
  return numbers_that(name, [](double value) { return value > 0.0 && value < 1.0; }, "a volume fraction in (0, 1)");
}

}  // namespace thicket::analysis
