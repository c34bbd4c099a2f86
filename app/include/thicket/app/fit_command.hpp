#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace thicket::app {

// `thicket fit KIND DATA.csv [options]`: fits one of the paper's relations (Eqs. 1-4) to columns of
// a CSV file and prints the parameters with standard errors as YAML on `out` (docs/fits.md).
// Exit codes: 0 fitted; 1 bad data (missing file or column, a cell that is not a number, too few
// rows, a fit that does not converge); 2 bad usage (unknown kind or option, missing option).
// A failure prints one line on `err` that names the file, line and column or the reason.
int fit_command(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace thicket::app
