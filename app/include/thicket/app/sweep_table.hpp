#pragma once
#include <string>

namespace thicket::app {

// A sweep's results as CSV text: one row per complete point of the sweep's index.yaml
// (docs/sweeps.md), with a column `point`, a column for each numeric grid value (the key path,
// e.g. `volume_fraction`), and every number of the point's summary: a steady-state mean as
// `rheology.eta_s` with `rheology.eta_s.stderr` beside it, a plain figure as `run.wall_seconds`.
// A point's missing figure is `nan`, which a fit refuses naming the cell. Throws
// std::runtime_error naming the file when the index or a summary cannot be read.
[[nodiscard]] std::string sweep_table_csv(const std::string& index_path);

}  // namespace thicket::app
