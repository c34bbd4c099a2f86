#pragma once
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace thicket::analysis {

// A CSV table with a header line of column names. Cells are kept as text and converted per column
// on request, so a column no fit uses (a label, a run name) is never an error. Format: fields
// separated by commas, spaces around them ignored, no quoting; blank lines and lines starting
// with '#' are skipped; Windows line ends and a UTF-8 byte-order mark are accepted.
class CsvTable {
 public:
  // Throws DataError naming the file if it cannot be opened, or FILE:LINE if a row has the
  // wrong number of fields or the header repeats or omits a name.
  static CsvTable read_file(const std::string& path);
  // `source` names the input in error messages (a file name).
  static CsvTable parse(std::istream& input, const std::string& source);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::vector<std::string>& column_names() const { return names_; }
  [[nodiscard]] std::size_t row_count() const { return rows_.size(); }
  [[nodiscard]] bool has_column(const std::string& name) const;

  // The column as numbers. Throws DataError naming the source and the columns there are if there
  // is no such column, or SOURCE:LINE:COLUMN and the cell if a cell is not a finite number.
  [[nodiscard]] std::vector<double> numbers(const std::string& name) const;
  // The same, and every value must be > 0 (error bars, distances to jamming).
  [[nodiscard]] std::vector<double> positive_numbers(const std::string& name) const;

 private:
  struct Cell {
    std::string text;
    std::size_t column = 0;  // 1-based character column where the field starts
  };
  struct Row {
    std::size_t line = 0;  // 1-based line in the source
    std::vector<Cell> cells;
  };

  [[nodiscard]] std::size_t index_of(const std::string& name) const;
  [[nodiscard]] std::string location(const Row& row, std::size_t column_index) const;

  std::string source_;
  std::vector<std::string> names_;
  std::vector<Row> rows_;
};

}  // namespace thicket::analysis
