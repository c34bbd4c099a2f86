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

  // One value of a table read from elsewhere than a CSV file (a sweep's index and summaries):
  // its text and where it was read, so that a message points into that file. An empty text is
  // a value the row lacks; `line` 0 means the row's own place.
  struct SourcedCell {
    std::string text;
    std::string file;
    std::size_t line = 0;
    std::size_t column = 0;  // 1-based
  };
  struct SourcedRow {
    std::string label;  // named in messages, e.g. the sweep point "point-0003"
    std::string file;   // where the row is written (its place for a value it lacks)
    std::size_t line = 0;
    std::size_t column = 0;
    std::vector<SourcedCell> cells;  // one per name
  };
  // Throws std::invalid_argument if a row has not one cell per name.
  static CsvTable from_rows(std::string source, std::vector<std::string> names, std::vector<SourcedRow> rows);

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::vector<std::string>& column_names() const { return names_; }
  [[nodiscard]] std::size_t row_count() const { return rows_.size(); }
  [[nodiscard]] bool has_column(const std::string& name) const;

  // The column as numbers. Throws DataError naming the source and the columns there are if there
  // is no such column, or SOURCE:LINE:COLUMN and the cell if a cell is not a finite number.
  [[nodiscard]] std::vector<double> numbers(const std::string& name) const;
  // The same, and every value must be > 0 (error bars, distances to jamming).
  [[nodiscard]] std::vector<double> positive_numbers(const std::string& name) const;
  // The same, and every value must be >= 0 (a probability density, a normalised force).
  [[nodiscard]] std::vector<double> non_negative_numbers(const std::string& name) const;
  // The same, and every value must be a volume fraction, in (0, 1).
  [[nodiscard]] std::vector<double> volume_fractions(const std::string& name) const;

 private:
  struct Cell {
    std::string text;
    std::size_t column = 0;  // 1-based character column where the field starts
    std::string file;        // empty: the table's source
    std::size_t line = 0;    // 0: the row's line
  };
  struct Row {
    std::size_t line = 0;  // 1-based line in the source
    std::vector<Cell> cells;
    std::string label;     // empty for a CSV line
    std::string file;      // empty: the table's source
    std::size_t column = 0;  // where the row starts, for a value it lacks (0 for a CSV line)
  };

  [[nodiscard]] std::size_t index_of(const std::string& name) const;
  [[nodiscard]] std::string location(const Row& row, std::size_t column_index) const;
  template <typename Accept>
  [[nodiscard]] std::vector<double> numbers_that(const std::string& name, Accept accept,
                                                 const std::string& expected) const;

  std::string source_;
  std::vector<std::string> names_;
  std::vector<Row> rows_;
};

}  // namespace thicket::analysis
