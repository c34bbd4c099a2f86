#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace thicket::app {

// `thicket sweep SWEEP.yaml [--jobs N]`: every point of the sweep's grid is validated first, then
// the points not yet complete run as `thicket run` child processes (N at a time), each into its
// own HDF5 file, and `index.yaml` beside them says what each point is and how it ended. Under
// `mpirun -np K` each rank takes the points whose number is its rank modulo K (docs/sweeps.md).
int sweep_command(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace thicket::app
