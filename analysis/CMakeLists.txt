# thicket::analysis: the paper's fits (Eqs. 1-4) as weighted least squares, and the CSV tables they
# read. Eigen only (its unsupported Levenberg-Marquardt): no dependency on the other thicket libraries.
thicket_add_library(analysis PUBLIC Eigen3::Eigen)
target_compile_features(thicket_analysis PUBLIC cxx_std_20)
