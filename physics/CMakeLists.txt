# thicket::physics: the DEM of dense suspensions (packing, Lees-Edwards box, force terms, integrator).
thicket_add_library(physics PUBLIC thicket::framework PRIVATE OpenMP::OpenMP_CXX)
