# thicket::graphs: the contact network as a Boost Graph, its analyses and exports.
# Boost::graph (compiled) is needed only by read_graphml.
thicket_add_library(graphs PUBLIC thicket::framework Boost::headers PRIVATE Boost::graph)
