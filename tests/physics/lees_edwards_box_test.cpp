#include "thicket/physics/lees_edwards_box.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "test_systems.hpp"

namespace thicket::physics {
namespace {

// Reconstructs the branch vector from the image offsets as ContactRecord documents it.
Vec3 from_image(const LeesEdwardsBox& box, const Vec3& x_i, const Vec3& x_j, const MinimumImage& m) {
  Vec3 image_of_j = x_j;
  image_of_j.x() += m.image[0] * box.size().x() + m.image[1] * box.offset();
  image_of_j.y() += m.image[1] * box.size().y();
  image_of_j.z() += m.image[2] * box.size().z();
  return image_of_j - x_i;
}

TEST(LeesEdwardsBox, OffsetIsShearRateTimesLyTimesTimeModLx) {
  LeesEdwardsBox box(Vec3(10, 8, 6), 0.5);
  box.advance(3.0);  // 0.5 * 8 * 3 = 12 -> 2 mod 10
  EXPECT_NEAR(box.offset(), 2.0, 1e-12);
  EXPECT_NEAR(box.travelled_shift(), 12.0, 1e-12);
}

TEST(LeesEdwardsBox, PairAcrossTheTopSeesTheShiftedImage) {
  LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 3.0);
  // i just below the top, j just above the bottom: j's image above is at x_j + Delta.
  const Vec3 x_i(5.0, 9.8, 5.0);
  const Vec3 x_j(2.3, 0.1, 5.0);
  const MinimumImage m = box.minimum_image(x_i, x_j);
  EXPECT_NEAR(m.branch.x(), 2.3 + 3.0 - 5.0, 1e-12);
  EXPECT_NEAR(m.branch.y(), 0.3, 1e-12);
  EXPECT_NEAR(m.branch.z(), 0.0, 1e-12);
  EXPECT_EQ(m.image[1], 1);
  EXPECT_TRUE(from_image(box, x_i, x_j, m).isApprox(m.branch, 1e-12));
  // Seen from j, the pair is the same with the opposite sign.
  const MinimumImage back = box.minimum_image(x_j, x_i);
  EXPECT_TRUE(back.branch.isApprox(-m.branch, 1e-12));
  EXPECT_EQ(back.image[1], -1);
}

TEST(LeesEdwardsBox, MinimumImageIsTheNearestLatticeImage) {
  // Brute force over the 5x5x5 nearest Lees-Edwards lattice images: x_j + (a Lx + b Delta, b Ly, c Lz).
  LeesEdwardsBox box(Vec3(7, 9, 8), 1.0, 4.1);
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 x_i(testing::unit_random(engine) * 7, testing::unit_random(engine) * 9, testing::unit_random(engine) * 8);
    const Vec3 x_j(testing::unit_random(engine) * 7, testing::unit_random(engine) * 9, testing::unit_random(engine) * 8);
    double nearest = 1e300;
    for (int a = -2; a <= 2; ++a)
      for (int b = -2; b <= 2; ++b)
        for (int c = -2; c <= 2; ++c) {
          const Vec3 image = x_j + Vec3(a * 7 + b * 4.1, b * 9, c * 8);
          nearest = std::min(nearest, (image - x_i).norm());
        }
    const MinimumImage m = box.minimum_image(x_i, x_j);
    EXPECT_TRUE(from_image(box, x_i, x_j, m).isApprox(m.branch, 1e-12));
    // The y-first construction is the true nearest image whenever that is within half the
    // smallest side (the range the neighbour list uses it in).
    if (nearest < 3.5) {
      EXPECT_NEAR(m.branch.norm(), nearest, 1e-12);
    }
  }
}

TEST(LeesEdwardsBox, WrappingThroughTheTopKeepsTheVelocityRelativeToTheFlow) {
  const double gdot = 0.7;
  LeesEdwardsBox box(Vec3(10, 8, 6), gdot, 2.5);
  const SimpleShearFlow flow = box.flow();
  Vec3 x(4.0, 8.3, 1.0);  // left through y = Ly
  Vec3 v = flow.velocity_at(Vec3(4.0, 8.3, 1.0)) + Vec3(0.1, 0.2, -0.3);
  const Vec3 peculiar = v - flow.velocity_at(x);
  box.wrap(x, v);
  EXPECT_NEAR(x.y(), 0.3, 1e-12);
  EXPECT_NEAR(x.x(), 4.0 - 2.5, 1e-12);
  EXPECT_NEAR(x.z(), 1.0, 1e-12);
  EXPECT_TRUE((v - flow.velocity_at(x)).isApprox(peculiar, 1e-12));
  EXPECT_NEAR(v.x(), flow.velocity_at(Vec3(0, 8.3, 0)).x() + 0.1 - gdot * 8.0, 1e-12);

  // And back down through y = 0: the reverse.
  Vec3 y(9.9, -0.2, 5.0);
  Vec3 w = flow.velocity_at(y) + Vec3(0.1, -0.2, 0.0);
  const Vec3 peculiar_down = w - flow.velocity_at(y);
  box.wrap(y, w);
  EXPECT_NEAR(y.y(), 7.8, 1e-12);
  EXPECT_NEAR(y.x(), 9.9 + 2.5 - 10.0, 1e-12);
  EXPECT_TRUE((w - flow.velocity_at(y)).isApprox(peculiar_down, 1e-12));
}

TEST(LeesEdwardsBox, AffinelyMovingSpheresAcrossTheBoundaryHaveNoRelativeVelocityToTheFlow) {
  // The velocity difference of the two spheres, through the image, is exactly the imposed
  // flow's difference over their separation, gdot r_y x_hat: no relative motion beyond it.
  const double gdot = 1.3;
  LeesEdwardsBox box(Vec3(10, 10, 10), gdot, 6.0);
  const SimpleShearFlow flow = box.flow();
  const Vec3 x_i(1.0, 0.2, 5.0);
  const Vec3 x_j(8.0, 9.6, 5.2);
  const MinimumImage m = box.minimum_image(x_i, x_j);
  ASSERT_EQ(m.image[1], -1);
  const Vec3 dv = box.relative_velocity(flow.velocity_at(x_i), flow.velocity_at(x_j), m.image);
  EXPECT_NEAR((dv - Vec3(gdot * m.branch.y(), 0, 0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace thicket::physics
