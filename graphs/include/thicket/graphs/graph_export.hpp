#pragma once
#include <iosfwd>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// GraphML (boost::write_graphml) with every grain property (id, radius, species, x, y, z) and
// every contact property (from_grain, normal_force, normal_contact_force, tangential_x/y/z,
// theta, state as "frictionless"/"sticking"/"sliding", branch_x/y/z, image_x/y/z). Doubles are
// written in shortest round-trip form, so reading the file back gives the same numbers.
void write_force_network_graphml(std::ostream& out, const ForceNetwork& network);
void write_force_network_graphml(std::ostream& out, const ForceSubnetwork& network);

// Reads what write_force_network_graphml wrote. Throws boost::graph_exception on malformed
// GraphML and std::invalid_argument on an unknown contact state.
[[nodiscard]] ForceNetwork read_force_network_graphml(std::istream& in);

// Graphviz DOT (boost::write_graphviz_dp) with the same properties; nodes are named by grain id.
void write_force_network_dot(std::ostream& out, const ForceNetwork& network);
void write_force_network_dot(std::ostream& out, const ForceSubnetwork& network);

}  // namespace thicket::graphs
