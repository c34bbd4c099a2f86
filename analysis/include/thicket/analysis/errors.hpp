#pragma once
#include <stdexcept>
#include <string>

namespace thicket::analysis {

// Bad input data: a missing file or column, a cell that is not a number, a negative error bar.
// The message names where: "FILE:LINE:COLUMN: column 'eta_s': expected a finite number, got 'abc'".
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A fit that cannot be made from data that read well: too few rows, a minimiser that does not
// converge, parameters the data do not determine. The message says which and why.
class FitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace thicket::analysis
