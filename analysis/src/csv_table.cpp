#include "thicket/analysis/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <string_view>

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

std::string CsvTable::location(const Row& row, std::size_t column_index) const {
  return source_ + ":" + std::to_string(row.line) + ":" + std::to_string(row.cells[column_index].column) + ": column '" +
         names_[column_index] + "'";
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
      throw DataError(location(row, index) + ": expected a finite number, got '" + text + "'");
    }
    values.push_back(value);
  }
  return values;
}

std::vector<double> CsvTable::positive_numbers(const std::string& name) const {
  std::vector<double> values = numbers(name);
  const std::size_t index = index_of(name);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] <= 0.0) {
      throw DataError(location(rows_[i], index) + ": expected a number > 0, got '" + rows_[i].cells[index].text + "'");
    }
  }
  return values;
}

}  // namespace thicket::analysis
