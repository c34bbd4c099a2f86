#pragma once
#include <string>

#include "thicket/analysis/csv_table.hpp"

namespace thicket::app {

// A sweep's results as a table: one row per complete point of the sweep's index.yaml
// (docs/sweeps.md), with a column `point`, a column for each numeric grid value (the key path,
// e.g. `volume_fraction`), and every number of the point's summary: a steady-state mean as
// `rheology.eta_s` with `rheology.eta_s.stderr` beside it, a plain figure as `run.wall_seconds`.
// Each value keeps where it was read (a grid value in index.yaml, a figure in the point's
// summary file), so a fit's refusal of a cell names that file, line and column and the point;
// a figure the point lacks is named at the point's entry in index.yaml. Throws
// std::runtime_error naming the file when the index or a summary cannot be read.
[[nodiscard]] analysis::CsvTable sweep_table(const std::string& index_path);

}  // namespace thicket::app
