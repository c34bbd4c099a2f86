#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace thicket::app {

// `thicket graph OUT.h5 --snapshot K|last (--format graphml|dot -o FILE | --stats [--subnetwork S])`:
// exports or analyses a stored contact network of a finished run without re-running it.
int graph_command(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace thicket::app
