#pragma once
// The vector types every thicket library shares. Eigen's fixed 3-vectors are not
// SIMD-aligned types, so they can be stored in std::vector without aligned allocators.
#include <Eigen/Core>

namespace thicket {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace thicket
