# thicket::physics: the DEM of dense suspensions (packing, Lees-Edwards box, force terms, integrator).
thicket_add_library(physics PUBLIC thicket::framework PRIVATE OpenMP::OpenMP_CXX)
# Highway's foreach_target includes the kernel's source again by this path, once per target.
target_include_directories(thicket_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${THICKET_HWY_INCLUDE_DIR})
# No contraction into fused multiply-adds in the SIMD kernel (the targets with FMA would round
# otherwise than the scalar form, and the runs would depend on the CPU).
set_source_files_properties(src/pair_kernels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
