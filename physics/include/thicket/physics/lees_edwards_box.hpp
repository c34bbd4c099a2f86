#pragma once
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include <array>
#include <cstdint>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/snapshot.hpp"
#include "thicket/physics/simple_shear_flow.hpp"

namespace thicket::physics {

// A pair separation through the Lees-Edwards minimum image: x_j + image . L (+ image[1] Delta in x)
// - x_i = branch (the convention of thicket::ContactRecord::image).
struct MinimumImage {
  Vec3 branch = Vec3::Zero();
  std::array<std::int32_t, 3> image{0, 0, 0};
};

// The periodic box [0, Lx) x [0, Ly) x [0, Lz) under simple shear with Lees-Edwards boundaries
// (Lees & Edwards 1972; docs/physics.md "Lees-Edwards periodic boundaries"): the periodic image
// one box above (y + Ly) moves with velocity gdot Ly in x and is shifted by
// Delta(t) = gdot Ly t mod Lx.
class LeesEdwardsBox {
 public:
  // `initial_offset` is Delta at time 0 (a restart continues the previous run's offset).
  LeesEdwardsBox(const Vec3& size, double shear_rate, double initial_offset = 0.0);

  [[nodiscard]] const Vec3& size() const { return size_; }
  [[nodiscard]] double volume() const { return size_.prod(); }
  [[nodiscard]] double shear_rate() const { return shear_rate_; }
  [[nodiscard]] SimpleShearFlow flow() const { return SimpleShearFlow{shear_rate_}; }
  // Delta in [0, Lx).
  [[nodiscard]] double offset() const { return offset_; }
  // The shift the images have moved through since construction, not reduced mod Lx: the
  // neighbour list needs how far the images moved, not where they are.
  [[nodiscard]] double travelled_shift() const { return travelled_shift_; }
  // The velocity of the image one box above relative to the box: gdot Ly x_hat.
  [[nodiscard]] Vec3 image_velocity() const { return {shear_rate_ * size_.y(), 0.0, 0.0}; }

  // Advances Delta by gdot Ly dt.
  void advance(double dt);
  // Shrinks (factor < 1) or stretches the box about the origin: the sides, Delta and the
  // travelled shift all scale by `factor`, so the lattice of images scales with the positions
  // (an affine compression; ShearCompression).
  void scale(double factor);

  // r_ij = x_j - x_i through the minimum image: first the y image (with its x shift), then
  // the ordinary minimum image in x and z. Exact for |r| < min(L)/2.
  [[nodiscard]] MinimumImage minimum_image(const Vec3& x_i, const Vec3& x_j) const;
  // v_j - v_i for the image of j named by `image`: the image above moves by +gdot Ly in x.
  [[nodiscard]] Vec3 relative_velocity(const Vec3& v_i, const Vec3& v_j,
                                       const std::array<std::int32_t, 3>& image) const;

  // Puts a particle back into the box. Leaving through y = Ly: y -= Ly, x -= Delta,
  // v_x -= gdot Ly (reverse through y = 0); x and z wrap plainly. Keeps the velocity
  // relative to the local imposed flow unchanged.
  void wrap(Vec3& position, Vec3& velocity) const;

  [[nodiscard]] BoxView view() const { return BoxView{size_, offset_, shear_rate_}; }

  // Checkpoints: the sides, Delta and the travelled shift, bit for bit (the shear rate is the scene's).
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  Vec3 size_;
  double shear_rate_;
  double offset_;
  double travelled_shift_ = 0.0;
};

}  // namespace thicket::physics
