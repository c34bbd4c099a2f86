#include "thicket/physics/pair_kernels.hpp"

#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace thicket::physics {
namespace {

// A batch of random pairs: unit-ish branches, velocities, spins and resistances of both signs
// (the pumps are negative in the model).
LubricationBatch random_batch(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  LubricationBatch batch{};
  for (std::size_t k = 0; k < pair_batch_size; ++k) {
    const bool used = k < count;
    batch.rx[k] = used ? uniform(engine) : 0.0;
    batch.ry[k] = used ? uniform(engine) : 0.0;
    batch.rz[k] = used ? 1.0 + 0.2 * uniform(engine) : 0.0;
    batch.distance[k] = used ? std::sqrt(batch.rx[k] * batch.rx[k] + batch.ry[k] * batch.ry[k] + batch.rz[k] * batch.rz[k]) : 1.0;
    batch.whole[k] = used && k % 5 == 0 ? 0.0 : 1.0;  // some pairs without the normal part
    for (double* lane : {batch.vx, batch.vy, batch.vz, batch.wix, batch.wiy, batch.wiz, batch.wjx, batch.wjy, batch.wjz,
                         batch.normal, batch.shear, batch.pump_i, batch.pump_j, batch.rotation_i, batch.rotation_j,
                         batch.rotation_ij}) {
      lane[k] = used ? 100.0 * uniform(engine) : 0.0;
    }
  }
  return batch;
}

TEST(LubricationKernels, EveryTargetThisCpuRunsGivesTheSameBits) {
  // The runs must not depend on the CPU they run on: the widest target (dispatched to) and
  // every narrower one, down to the compiler's baseline, give every output bitwise alike, for a
  // full batch and for one whose last lanes are padding.
  const std::vector<PairKernelsTarget> kernels = runnable_pair_kernels();
  ASSERT_FALSE(kernels.empty());
  EXPECT_STREQ(kernels.front().target, pair_kernels_target());
  for (const std::size_t count : {pair_batch_size, std::size_t{61}, std::size_t{1}}) {
    const LubricationBatch input = random_batch(count, 3 + count);
    LubricationBatch reference = input;
    kernels.back().full_lubrication(reference, count);
    LubricationBatch normal_reference = input;
    kernels.back().normal_lubrication(normal_reference, count);
    for (const PairKernelsTarget& kernel : kernels) {
      LubricationBatch normal = input;
      kernel.normal_lubrication(normal, count);
      for (std::size_t k = 0; k < count; ++k) {
        for (const auto member : {&LubricationBatch::fx, &LubricationBatch::fy, &LubricationBatch::fz}) {
          ASSERT_EQ((normal.*member)[k], (normal_reference.*member)[k])
              << "normal model, " << kernel.target << ", lane " << k << " of " << count;
        }
      }
      LubricationBatch batch = input;
      kernel.full_lubrication(batch, count);
      for (std::size_t k = 0; k < count; ++k) {
        for (const auto member : {&LubricationBatch::fx, &LubricationBatch::fy, &LubricationBatch::fz,
                                  &LubricationBatch::tix, &LubricationBatch::tiy, &LubricationBatch::tiz,
                                  &LubricationBatch::tjx, &LubricationBatch::tjy, &LubricationBatch::tjz}) {
          ASSERT_EQ((batch.*member)[k], (reference.*member)[k])
              << kernel.target << " against " << kernels.back().target << ", lane " << k << " of " << count;
        }
      }
    }
  }
}

TEST(ContactKernel, EveryTargetThisCpuRunsGivesTheSameBits) {
  // Random touching pairs, half of them with a stored spring, under a critical load that leaves
  // some without friction and a bound that sets many sliding: every output of every runnable
  // target bitwise that of the compiler's baseline.
  std::mt19937_64 engine(21);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  ContactBatch input{};
  for (std::size_t k = 0; k < pair_batch_size; ++k) {
    input.rx[k] = uniform(engine);
    input.ry[k] = uniform(engine);
    input.rz[k] = 0.9 + 0.1 * uniform(engine);
    input.distance[k] = std::sqrt(input.rx[k] * input.rx[k] + input.ry[k] * input.ry[k] + input.rz[k] * input.rz[k]);
    input.touching[k] = input.distance[k] * (1.0 + 0.01 * (1.0 + uniform(engine)));
    for (double* lane : {input.vx, input.vy, input.vz, input.wix, input.wiy, input.wiz, input.wjx, input.wjy,
                         input.wjz}) {
      lane[k] = uniform(engine);
    }
    input.damping[k] = 2.0 + uniform(engine);
    input.a_i[k] = k % 2 ? 0.5 : 0.7;
    input.a_j[k] = k % 3 ? 0.5 : 0.7;
    input.held[k] = k % 2 ? 1.0 : 0.0;
    input.sx[k] = 1e-3 * uniform(engine);
    input.sy[k] = 1e-3 * uniform(engine);
    input.sz[k] = 1e-3 * uniform(engine);
  }
  ContactLaw law;
  law.stiffness = 1e4;
  law.tangential_stiffness = 3e4;
  law.timestep = 1e-3;
  law.with_friction = true;
  law.friction = 0.5;
  law.critical_load = 60.0;  // F_n = 1e4 x (0 to 0.02 of the distance): some below
  const std::vector<PairKernelsTarget> kernels = runnable_pair_kernels();
  double states[3] = {0, 0, 0};
  for (const std::size_t count : {pair_batch_size, std::size_t{45}}) {
    ContactBatch reference = input;
    kernels.back().contact(law, reference, count);
    for (std::size_t k = 0; k < count; ++k) ++states[static_cast<int>(reference.state[k])];
    for (const PairKernelsTarget& kernel : kernels) {
      ContactBatch batch = input;
      kernel.contact(law, batch, count);
      for (std::size_t k = 0; k < count; ++k) {
        for (const auto member : {&ContactBatch::fx, &ContactBatch::fy, &ContactBatch::fz, &ContactBatch::normal_force,
                                  &ContactBatch::cx, &ContactBatch::cy, &ContactBatch::cz, &ContactBatch::sx,
                                  &ContactBatch::sy, &ContactBatch::sz, &ContactBatch::state}) {
          ASSERT_EQ((batch.*member)[k], (reference.*member)[k])
              << kernel.target << " against " << kernels.back().target << ", lane " << k << " of " << count;
        }
      }
    }
  }
  EXPECT_GT(states[0], 5);  // frictionless (below F_CLM)
  EXPECT_GT(states[1], 5);  // sticking
  EXPECT_GT(states[2], 5);  // sliding
}

TEST(LubricationKernels, AFullModelLaneIsTheScalarFormulasOfItsPair) {
  // One lane by hand: a pair along z at rest but for a closing speed, and one spin, in the
  // operations' order: F = -(S + X)(v.n) n + ..., T_i = -Y^B_11 (v x n) - (I - nn).(Y^C_11 w_i).
  LubricationBatch batch = random_batch(0, 1);
  batch.rz[0] = 2.0;
  batch.distance[0] = 2.0;
  batch.vz[0] = -0.5;   // approach -0.5 along n = z
  batch.vx[0] = 0.25;   // a sliding part
  batch.wiy[0] = 2.0;   // omega_i along y
  batch.normal[0] = 7.0;
  batch.shear[0] = 3.0;
  batch.pump_i[0] = -1.5;
  batch.pump_j[0] = -0.5;
  batch.rotation_i[0] = 0.75;
  batch.rotation_j[0] = 0.6;
  batch.rotation_ij[0] = 0.1;
  batch.whole[0] = 1.0;
  full_lubrication_kernel(batch, 1);
  // n = z, v.n = -0.5: normal part -7 (-0.5) = 3.5 along z; tangential -3 * 0.25 along x; pump
  // Y^B_11 (omega_i x n) = -1.5 (2 y x z) = -1.5 * 2 x = -3 x.
  EXPECT_EQ(batch.fx[0], -3.0 * 0.25 + -1.5 * 2.0);
  EXPECT_EQ(batch.fy[0], 0.0);
  EXPECT_EQ(batch.fz[0], 3.5);
  // v x n = (0.25, 0, -0.5) x z = (0, -0.25, 0); T_i = 1.5 (0, -0.25, 0) - 0.75 (0, 2, 0).
  EXPECT_EQ(batch.tix[0], 0.0);
  EXPECT_EQ(batch.tiy[0], 1.5 * -0.25 - 0.75 * 2.0);
  EXPECT_EQ(batch.tiz[0], 0.0);
  // T_j = 0.5 (v x n) - (I - nn).(Y^C_12 omega_i) = (0, -0.125 - 0.2, 0).
  EXPECT_EQ(batch.tjy[0], 0.5 * -0.25 - 0.1 * 2.0);
}

}  // namespace
}  // namespace thicket::physics
