#pragma once
#include "thicket/framework/linear_algebra.hpp"

namespace thicket::physics {

// The imposed simple shear: flow x, gradient y, vorticity z (docs/physics.md, "Notation").
//   u_inf(x) = gdot y x_hat, omega_inf = -(gdot/2) z_hat, E_inf = (gdot/2)(x_hat y_hat + y_hat x_hat).
// y is measured from the bottom of the Lees-Edwards box, so u_inf = 0 at y = 0.
struct SimpleShearFlow {
  double shear_rate = 0.0;

  [[nodiscard]] Vec3 velocity_at(const Vec3& position) const {
    return {shear_rate * position.y(), 0.0, 0.0};
  }
  [[nodiscard]] Vec3 angular_velocity() const { return {0.0, 0.0, -0.5 * shear_rate}; }
  [[nodiscard]] Mat3 strain_rate() const {
    Mat3 e = Mat3::Zero();
    e(0, 1) = e(1, 0) = 0.5 * shear_rate;
    return e;
  }
};

}  // namespace thicket::physics
