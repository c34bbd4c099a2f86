// `compression`: the box shrinking under shear, its images, the neighbour list through it, and
// the velocities relative to the flow.
#include "thicket/physics/shear_compression.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/physics/dem_module.hpp"

namespace thicket::physics {
namespace {

TEST(ShearCompression, TheVolumeFractionRisesLinearlyWithStrainAndStops) {
  const Vec3 start(10.0, 11.0, 12.0);
  const ShearCompression compression(start, 0.5, 0.6, 0.2);
  EXPECT_DOUBLE_EQ(compression.end_strain(), 0.5);
  for (const double strain : {0.0, 0.1, 0.25, 0.4999}) {
    const Vec3 size = compression.size_at(strain);
    EXPECT_NEAR(0.5 * start.prod() / size.prod(), 0.5 + 0.2 * strain, 1e-13);
    EXPECT_NEAR(size.y() / size.x(), 1.1, 1e-14);  // isotropic
  }
  EXPECT_EQ(compression.size_at(0.5), compression.end_size());
  EXPECT_EQ(compression.size_at(7.0), compression.end_size());
  EXPECT_NEAR(0.5 * start.prod() / compression.end_size().prod(), 0.6, 1e-14);
  EXPECT_THROW(ShearCompression(start, 0.6, 0.5, 0.2), std::invalid_argument);
  EXPECT_THROW(ShearCompression(start, 0.5, 0.6, 0.0), std::invalid_argument);
}

TEST(ShearCompression, AScaledBoxScalesEverySeparationAcrossTheShearedBoundaryToo) {
  LeesEdwardsBox box(Vec3(8.0, 9.0, 10.0), 1.0, 3.3);
  box.advance(0.7);
  const Vec3 a(1.0, 0.5, 9.5);
  const Vec3 b(7.5, 8.7, 0.2);  // one layer up, across x and z too
  const MinimumImage before = box.minimum_image(a, b);
  ASSERT_NE(before.image[1], 0);
  const double factor = 0.97;
  const double offset = box.offset();
  box.scale(factor);
  const MinimumImage after = box.minimum_image(factor * a, factor * b);
  EXPECT_LT((after.branch - factor * before.branch).norm(), 1e-13);
  EXPECT_EQ(after.image, before.image);
  EXPECT_NEAR(box.offset(), factor * offset, 1e-14);
  EXPECT_NEAR(box.size().x(), factor * 8.0, 1e-14);
}

std::unique_ptr<DemModule> compressed_suspension(std::uint64_t seed, const ShearCompression& compression,
                                                 std::vector<std::unique_ptr<ForceTerm>> terms, double dt) {
  testing::ShearedState state = testing::sheared_state(seed);
  DemOptions options;
  options.timestep = dt;
  options.compression = compression;
  return std::make_unique<DemModule>(std::move(state.particles), LeesEdwardsBox(state.box_size, 1.0), std::move(terms),
                                     std::move(options));
}

double solid_volume(const ParticleSystem& particles) {
  double volume = 0.0;
  for (const double a : particles.radius) volume += 4.0 / 3.0 * std::numbers::pi * a * a * a;
  return volume;
}

TEST(ShearCompressionInAModule, ListedContactsAreExactlyTheOverlappingPairsWhileCompressing) {
  // As DemModule.ListedContactsAreExactlyTheOverlappingPairsWhileShearing, with the box
  // shrinking from phi 0.30 to 0.36 over strain 0.6: the rebuild rule must count the pairs the
  // compression brings closer.
  const testing::ShearedState reference = testing::sheared_state(5);
  const ShearCompression compression(reference.box_size, 0.3, 0.36, 0.1);
  std::vector<std::unique_ptr<ForceTerm>> terms = testing::contact_only({1e3, 5.0});
  terms.push_back(std::make_unique<StokesDrag>(1.0));
  auto module = compressed_suspension(5, compression, std::move(terms), 2e-3);
  std::int64_t builds_while_compressing = 0;
  while (module->clock().strain < 0.7) {
    module->advance(1);
    if (module->clock().strain < 0.6) builds_while_compressing = module->neighbour_list()->builds();
    const SnapshotView& view = module->snapshot(Need::contacts | Need::positions);
    std::size_t overlapping = 0;
    for (std::size_t i = 0; i < view.positions().size(); ++i) {
      for (std::size_t j = i + 1; j < view.positions().size(); ++j) {
        const double touching = view.radii()[i] + view.radii()[j];
        overlapping += module->box().minimum_image(view.positions()[i], view.positions()[j]).branch.norm() < touching;
      }
    }
    ASSERT_EQ(view.contacts().size(), overlapping) << "step " << view.clock.step;
    const double expected = std::min(0.36, 0.3 + 0.1 * module->clock().strain);
    ASSERT_NEAR(module->volume_fraction(), expected, 1e-12) << "step " << view.clock.step;
  }
  EXPECT_GT(builds_while_compressing, 2);
  EXPECT_NEAR(solid_volume(module->particles()) / module->box().volume(), 0.36, 1e-12);
  EXPECT_EQ(module->box().size(), compression.end_size());
}

TEST(ShearCompressionInAModule, VelocitiesRelativeToTheFlowAreKeptAndPositionsScale) {
  // No forces, and no motion across the gradient (v_y = 0): each sphere keeps its velocity
  // relative to the imposed flow, v - gdot y x_hat, while the compression moves y.
  testing::ShearedState state = testing::sheared_state(9);
  for (auto& v : state.particles.velocity) v.y() = 0.0;
  const SimpleShearFlow flow{1.0};
  std::vector<Vec3> peculiar;
  for (std::size_t k = 0; k < state.particles.size(); ++k) {
    peculiar.push_back(state.particles.velocity[k] - flow.velocity_at(state.particles.position[k]));
  }
  const ShearCompression compression(state.box_size, 0.3, 0.33, 0.3);
  DemOptions options;
  options.timestep = 1e-3;
  options.compression = compression;
  std::vector<double> heights;
  for (const Vec3& x : state.particles.position) heights.push_back(x.y());
  DemModule module(std::move(state.particles), LeesEdwardsBox(state.box_size, 1.0), {}, options);
  module.advance(200);  // strain 0.2: past the end (0.1)
  const double factor = compression.end_size().y() / compression.size_at(0.0).y();
  const ParticleSystem& p = module.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_LT((p.velocity[k] - flow.velocity_at(p.position[k]) - peculiar[k]).norm(), 1e-12) << k;
    EXPECT_NEAR(p.position[k].y(), factor * heights[k], 1e-12) << k;
  }
}

}  // namespace
}  // namespace thicket::physics
