#pragma once
// Pair kernels for batches of pairs side by side (structure of arrays), in SIMD lanes of the
// widest instruction set the CPU has (Highway's foreach_target, dispatched at run time:
// physics/src/pair_kernels.cpp). Each lane does the scalar loop's operations in its order with
// no fused multiply-add, so every target gives the same bits as the scalar form and as each
// other (tests/physics/pair_kernels_test.cpp).
#include <cstddef>
#include <vector>

namespace thicket::physics {

// Pairs per batch: a multiple of every target's lane count (8 doubles for AVX-512).
inline constexpr std::size_t pair_batch_size = 64;

template <class T>
using BatchLanes = T[pair_batch_size];

// The `full` lubrication model's pair force and torques (LubricationForce, docs/physics.md).
struct alignas(64) LubricationBatch {
  // Inputs, per pair: the branch r_ij, |r_ij|, v_ij (image velocity included), the two spheres'
  // angular velocities and the resistances at the pair's h_eff (normal = S + X).
  alignas(64) BatchLanes<double> rx, ry, rz, distance;
  alignas(64) BatchLanes<double> vx, vy, vz;
  alignas(64) BatchLanes<double> wix, wiy, wiz, wjx, wjy, wjz;
  alignas(64) BatchLanes<double> normal, shear, pump_i, pump_j, rotation_i, rotation_j, rotation_ij;
  // 1: the pair's whole force; 0: all of it but the normal resistance's (`full`, a touching pair
  // in the part apart of multiple time steps: its normal resistance acts on the substeps).
  alignas(64) BatchLanes<double> whole;
  // Outputs: the force on i (on j: its negation) and the torques on i and on j.
  alignas(64) BatchLanes<double> fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz;
};

// The touching pairs' Hookean contact with its dashpot and the Silbert tangential spring with
// Coulomb's bound and the critical load model (ContactForce, docs/physics.md).
struct ContactLaw {
  double stiffness = 0.0;              // k_n
  double tangential_stiffness = 0.0;   // k_t
  double timestep = 0.0;               // the slip's integration step
  bool advance_history = true;         // integrate the slip (not at a run's first evaluation)
  bool with_friction = false;          // mu > 0: the spring is looked at and updated
  double friction = 0.0;               // FrictionLaw's mu, F_CLM and cap
  double critical_load = 0.0;
  bool reduced_cap = false;
};

struct alignas(64) ContactBatch {
  // Inputs, per touching pair: the branch, |r_ij|, a_i + a_j, v_ij, the pair's dashpot, the
  // radii, angular velocities and the stored stretch (held: 1 where the slot holds a spring).
  alignas(64) BatchLanes<double> rx, ry, rz, distance, touching;
  alignas(64) BatchLanes<double> vx, vy, vz, damping;
  alignas(64) BatchLanes<double> a_i, a_j, wix, wiy, wiz, wjx, wjy, wjz;
  alignas(64) BatchLanes<double> sx, sy, sz, held;
  // Outputs: the force on i, F_n, the new stretch, n x F_t (the torques are a_i and a_j times
  // it) and the contact's state (0 frictionless, 1 sticking, 2 sliding).
  alignas(64) BatchLanes<double> fx, fy, fz, normal_force, cx, cy, cz, state;
  // (sx, sy, sz are overwritten with the new stretch.)
};

inline constexpr double contact_state_frictionless = 0.0;
inline constexpr double contact_state_sticking = 1.0;
inline constexpr double contact_state_sliding = 2.0;

// Fill the outputs of pairs [0, count) (count <= pair_batch_size). The lanes past count up to
// the next multiple of 8 are computed too: these functions set their inputs finite (the
// targets' raw kernels of runnable_pair_kernels() leave that to their caller).
void full_lubrication_kernel(LubricationBatch& batch, std::size_t count);
// The `normal` model: F = -S (v_ij . n) n from `normal` = S, into fx, fy, fz only.
void normal_lubrication_kernel(LubricationBatch& batch, std::size_t count);
void contact_kernel(const ContactLaw& law, ContactBatch& batch, std::size_t count);

// The instruction set the kernels run on here (e.g. "AVX3" for AVX-512, "AVX2").
const char* pair_kernels_target();

// Every compiled target this CPU can run, widest first (the first is the one dispatched to),
// for the test that they all give the same bits.
struct PairKernelsTarget {
  const char* target;
  void (*full_lubrication)(LubricationBatch& batch, std::size_t count);
  void (*normal_lubrication)(LubricationBatch& batch, std::size_t count);
  void (*contact)(const ContactLaw& law, ContactBatch& batch, std::size_t count);
};
std::vector<PairKernelsTarget> runnable_pair_kernels();

}  // namespace thicket::physics
