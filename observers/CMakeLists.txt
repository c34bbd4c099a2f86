# thicket::observers: the built-in observers (rheology, coordination, force_distribution, mobilization).
thicket_add_library(observers PUBLIC thicket::framework thicket::graphs)
