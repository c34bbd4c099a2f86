#include "thicket/physics/lees_edwards_box.hpp"

#include <cmath>
#include <stdexcept>

namespace thicket::physics {
namespace {

// x - floor(x / L) L lands in [0, L] in floating point; the upper end is folded back to 0.
double wrap_coordinate(double x, double length) {
  double wrapped = x - std::floor(x / length) * length;
  if (wrapped >= length) wrapped -= length;
  if (wrapped < 0.0) wrapped = 0.0;
  return wrapped;
}

std::int32_t nearest_image(double separation, double length) {
  return static_cast<std::int32_t>(-std::nearbyint(separation / length));
}

}  // namespace

LeesEdwardsBox::LeesEdwardsBox(const Vec3& size, double shear_rate, double initial_offset)
    : size_(size), shear_rate_(shear_rate), offset_(0.0) {
  if (!(size.minCoeff() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument("LeesEdwardsBox: the box size must be positive and finite");
  }
  offset_ = wrap_coordinate(initial_offset, size_.x());
}

void LeesEdwardsBox::advance(double dt) {
  const double shift = shear_rate_ * size_.y() * dt;
  travelled_shift_ += shift;
  offset_ = wrap_coordinate(offset_ + shift, size_.x());
}

void LeesEdwardsBox::scale(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) throw std::invalid_argument("LeesEdwardsBox: bad scale factor");
  size_ *= factor;
  travelled_shift_ *= factor;
  offset_ = wrap_coordinate(offset_ * factor, size_.x());
}

MinimumImage LeesEdwardsBox::minimum_image(const Vec3& x_i, const Vec3& x_j) const {
  MinimumImage result;
  Vec3 r = x_j - x_i;
  // The y image first: the layer above (image[1] = +1) is shifted by +Delta in x.
  const std::int32_t ny = nearest_image(r.y(), size_.y());
  r.y() += ny * size_.y();
  r.x() += ny * offset_;
  const std::int32_t nx = nearest_image(r.x(), size_.x());
  r.x() += nx * size_.x();
  const std::int32_t nz = nearest_image(r.z(), size_.z());
  r.z() += nz * size_.z();
  result.branch = r;
  result.image = {nx, ny, nz};
  return result;
}

Vec3 LeesEdwardsBox::relative_velocity(const Vec3& v_i, const Vec3& v_j,
                                       const std::array<std::int32_t, 3>& image) const {
  Vec3 dv = v_j - v_i;
  dv.x() += image[1] * shear_rate_ * size_.y();
  return dv;
}

void LeesEdwardsBox::wrap(Vec3& position, Vec3& velocity) const {
  const double crossings = std::floor(position.y() / size_.y());
  if (crossings != 0.0) {
    position.y() -= crossings * size_.y();
    position.x() -= crossings * offset_;
    velocity.x() -= crossings * shear_rate_ * size_.y();
  }
  position.x() = wrap_coordinate(position.x(), size_.x());
  position.y() = wrap_coordinate(position.y(), size_.y());
  position.z() = wrap_coordinate(position.z(), size_.z());
}

void LeesEdwardsBox::write_checkpoint(Sink& state) const {
  const double size[3] = {size_.x(), size_.y(), size_.z()};
  state.write("size", std::span<const double>(size), {3});
  write_value(state, "offset", offset_);
  write_value(state, "travelled_shift", travelled_shift_);
}

void LeesEdwardsBox::read_checkpoint(const StateReader& state) {
  const std::vector<double> size = state.reals("size");
  if (size.size() != 3) throw std::runtime_error(state.path() + "/size: does not hold 3 values");
  size_ = Vec3(size[0], size[1], size[2]);
  offset_ = state.real("offset");
  travelled_shift_ = state.real("travelled_shift");
  if (!std::isfinite(offset_) || !std::isfinite(travelled_shift_) || !(size_.minCoeff() > 0.0)) {
    throw std::runtime_error(state.path() + ": the checkpoint's box is not finite and positive");
  }
}

}  // namespace thicket::physics
