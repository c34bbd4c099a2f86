// The pair kernels in SIMD lanes (the lubrication's forces and torques, the contacts' with
// their friction), compiled once per instruction set by Highway's foreach_target (this file is
// included again for each) and dispatched at run time to the widest one the CPU has. No MulAdd
// (and -ffp-contract=off): a fused multiply-add would round once where the scalar form rounds
// twice, and the runs would depend on the CPU.
//
// Only Highway's headers are used. The dispatch is this file's own, from the CPU's feature bits
// (__builtin_cpu_supports), not libhwy.so's: that library's start-up code stops valgrind 3.19
// (SIGILL in hwy::platform::TimerResolution), whose callgrind the benchmarks count with.
// The kernels need no F16C, PCLMUL or AES, so the targets are compiled without them and the
// dispatch need not ask for them.
#define HWY_DISABLE_F16C
#define HWY_DISABLE_PCLMUL_AES
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/pair_kernels.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include <initializer_list>

#include "thicket/physics/pair_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace thicket::physics::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void FullLubricationKernel(LubricationBatch& b, std::size_t count) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t k = 0; k < count; k += lanes) {
    // n = r_ij / |r_ij|, the approach speed v_ij . n, as the scalar loop computes them.
    const auto inverse = hn::Div(hn::Set(d, 1.0), hn::Load(d, b.distance + k));
    const auto nx = hn::Mul(hn::Load(d, b.rx + k), inverse);
    const auto ny = hn::Mul(hn::Load(d, b.ry + k), inverse);
    const auto nz = hn::Mul(hn::Load(d, b.rz + k), inverse);
    const auto vx = hn::Load(d, b.vx + k);
    const auto vy = hn::Load(d, b.vy + k);
    const auto vz = hn::Load(d, b.vz + k);
    const auto approach = hn::Add(hn::Add(hn::Mul(vx, nx), hn::Mul(vy, ny)), hn::Mul(vz, nz));
    // -(S + X)(v_ij . n) n
    const auto magnitude = hn::Mul(hn::Neg(hn::Load(d, b.normal + k)), approach);
    // + (-Y^A) (I - nn).v_ij + Y^B_11 (omega_i x n) + Y^B_21 (omega_j x n)
    const auto tx = hn::Sub(vx, hn::Mul(approach, nx));
    const auto ty = hn::Sub(vy, hn::Mul(approach, ny));
    const auto tz = hn::Sub(vz, hn::Mul(approach, nz));
    const auto shear = hn::Neg(hn::Load(d, b.shear + k));
    const auto pump_i = hn::Load(d, b.pump_i + k);
    const auto pump_j = hn::Load(d, b.pump_j + k);
    const auto wix = hn::Load(d, b.wix + k);
    const auto wiy = hn::Load(d, b.wiy + k);
    const auto wiz = hn::Load(d, b.wiz + k);
    const auto wjx = hn::Load(d, b.wjx + k);
    const auto wjy = hn::Load(d, b.wjy + k);
    const auto wjz = hn::Load(d, b.wjz + k);
    const auto cross = [](auto ay, auto az, auto by, auto bz) { return hn::Sub(hn::Mul(ay, bz), hn::Mul(az, by)); };
    const auto term = [&](auto t, auto ci, auto cj) {
      return hn::Add(hn::Add(hn::Mul(shear, t), hn::Mul(pump_i, ci)), hn::Mul(pump_j, cj));
    };
    // Without the normal resistance's part (b.whole 0) the scalar form starts from +0.
    const auto whole = hn::Gt(hn::Load(d, b.whole + k), hn::Zero(d));
    const auto normal_part = [&](auto n) { return hn::IfThenElseZero(whole, hn::Mul(magnitude, n)); };
    hn::Store(hn::Add(normal_part(nx), term(tx, cross(wiy, wiz, ny, nz), cross(wjy, wjz, ny, nz))), d, b.fx + k);
    hn::Store(hn::Add(normal_part(ny), term(ty, cross(wiz, wix, nz, nx), cross(wjz, wjx, nz, nx))), d, b.fy + k);
    hn::Store(hn::Add(normal_part(nz), term(tz, cross(wix, wiy, nx, ny), cross(wjx, wjy, nx, ny))), d, b.fz + k);
    // T_i = -Y^B_11 (v_ij x n) - (I - nn).(Y^C_11 omega_i + Y^C_12 omega_j); T_j the same with
    // i <-> j (Y^B_21, Y^C_11 seen from j).
    const auto sx = cross(vy, vz, ny, nz);
    const auto sy = cross(vz, vx, nz, nx);
    const auto sz = cross(vx, vy, nx, ny);
    const auto rotation_ij = hn::Load(d, b.rotation_ij + k);
    const auto torque = [&](auto pump, auto rotation_own, auto ox, auto oy, auto oz, auto px, auto py, auto pz,
                            double* out_x, double* out_y, double* out_z) {
      const auto ux = hn::Add(hn::Mul(rotation_own, ox), hn::Mul(rotation_ij, px));
      const auto uy = hn::Add(hn::Mul(rotation_own, oy), hn::Mul(rotation_ij, py));
      const auto uz = hn::Add(hn::Mul(rotation_own, oz), hn::Mul(rotation_ij, pz));
      const auto along = hn::Add(hn::Add(hn::Mul(ux, nx), hn::Mul(uy, ny)), hn::Mul(uz, nz));
      const auto minus_pump = hn::Neg(pump);
      hn::Store(hn::Sub(hn::Mul(minus_pump, sx), hn::Sub(ux, hn::Mul(along, nx))), d, out_x);
      hn::Store(hn::Sub(hn::Mul(minus_pump, sy), hn::Sub(uy, hn::Mul(along, ny))), d, out_y);
      hn::Store(hn::Sub(hn::Mul(minus_pump, sz), hn::Sub(uz, hn::Mul(along, nz))), d, out_z);
    };
    torque(pump_i, hn::Load(d, b.rotation_i + k), wix, wiy, wiz, wjx, wjy, wjz, b.tix + k, b.tiy + k, b.tiz + k);
    torque(pump_j, hn::Load(d, b.rotation_j + k), wjx, wjy, wjz, wix, wiy, wiz, b.tjx + k, b.tjy + k, b.tjz + k);
  }
}

void NormalLubricationKernel(LubricationBatch& b, std::size_t count) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t k = 0; k < count; k += lanes) {
    const auto inverse = hn::Div(hn::Set(d, 1.0), hn::Load(d, b.distance + k));
    const auto nx = hn::Mul(hn::Load(d, b.rx + k), inverse);
    const auto ny = hn::Mul(hn::Load(d, b.ry + k), inverse);
    const auto nz = hn::Mul(hn::Load(d, b.rz + k), inverse);
    const auto approach = hn::Add(hn::Add(hn::Mul(hn::Load(d, b.vx + k), nx), hn::Mul(hn::Load(d, b.vy + k), ny)),
                                  hn::Mul(hn::Load(d, b.vz + k), nz));
    // -(S (v_ij . n)) n
    const auto minus_normal = hn::Neg(hn::Mul(hn::Load(d, b.normal + k), approach));
    hn::Store(hn::Mul(minus_normal, nx), d, b.fx + k);
    hn::Store(hn::Mul(minus_normal, ny), d, b.fy + k);
    hn::Store(hn::Mul(minus_normal, nz), d, b.fz + k);
  }
}

void ContactKernel(const ContactLaw& law, ContactBatch& b, std::size_t count) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  const auto zero = hn::Zero(d);
  const auto stiffness = hn::Set(d, law.stiffness);
  const auto minus_tangential_stiffness = hn::Set(d, -law.tangential_stiffness);
  const auto dt = hn::Set(d, law.timestep);
  const auto friction = hn::Set(d, law.friction);
  const auto critical_load = hn::Set(d, law.critical_load);
  for (std::size_t k = 0; k < count; k += lanes) {
    const auto distance = hn::Load(d, b.distance + k);
    const auto inverse = hn::Div(hn::Set(d, 1.0), distance);
    const auto nx = hn::Mul(hn::Load(d, b.rx + k), inverse);
    const auto ny = hn::Mul(hn::Load(d, b.ry + k), inverse);
    const auto nz = hn::Mul(hn::Load(d, b.rz + k), inverse);
    const auto overlap = hn::Sub(hn::Load(d, b.touching + k), distance);
    const auto vx = hn::Load(d, b.vx + k);
    const auto vy = hn::Load(d, b.vy + k);
    const auto vz = hn::Load(d, b.vz + k);
    const auto approach = hn::Add(hn::Add(hn::Mul(vx, nx), hn::Mul(vy, ny)), hn::Mul(vz, nz));
    // F_n = k_n delta + gamma (v_ij . n)
    const auto normal_force = hn::Add(hn::Mul(stiffness, overlap), hn::Mul(hn::Load(d, b.damping + k), approach));
    hn::Store(normal_force, d, b.normal_force + k);
    auto tx = zero;
    auto ty = zero;
    auto tz = zero;
    if (law.with_friction) {
      // ContactForce::apply_friction's steps, lane by lane: the law's activity and bound, (1)
      // the stored stretch turned into the tangent plane, (2) the slip over the step, (3) the
      // spring force, (4) Coulomb's cap.
      const auto load = hn::Abs(normal_force);
      const auto active = hn::Gt(load, critical_load);
      const auto bound = hn::Mul(friction, law.reduced_cap ? hn::Sub(load, critical_load) : load);
      const auto stored_x = hn::Load(d, b.sx + k);
      const auto stored_y = hn::Load(d, b.sy + k);
      const auto stored_z = hn::Load(d, b.sz + k);
      const auto along = hn::Add(hn::Add(hn::Mul(stored_x, nx), hn::Mul(stored_y, ny)), hn::Mul(stored_z, nz));
      const auto px = hn::Sub(stored_x, hn::Mul(along, nx));
      const auto py = hn::Sub(stored_y, hn::Mul(along, ny));
      const auto pz = hn::Sub(stored_z, hn::Mul(along, nz));
      const auto stored_sq =
          hn::Add(hn::Add(hn::Mul(stored_x, stored_x), hn::Mul(stored_y, stored_y)), hn::Mul(stored_z, stored_z));
      const auto projected_sq = hn::Add(hn::Add(hn::Mul(px, px), hn::Mul(py, py)), hn::Mul(pz, pz));
      const auto turned = hn::And(hn::Gt(hn::Load(d, b.held + k), zero), hn::Gt(projected_sq, zero));
      const auto scale = hn::Sqrt(hn::Div(stored_sq, projected_sq));
      auto sx = hn::IfThenElseZero(turned, hn::Mul(scale, px));
      auto sy = hn::IfThenElseZero(turned, hn::Mul(scale, py));
      auto sz = hn::IfThenElseZero(turned, hn::Mul(scale, pz));
      if (law.advance_history) {
        const auto a_i = hn::Load(d, b.a_i + k);
        const auto a_j = hn::Load(d, b.a_j + k);
        const auto wx = hn::Add(hn::Mul(a_i, hn::Load(d, b.wix + k)), hn::Mul(a_j, hn::Load(d, b.wjx + k)));
        const auto wy = hn::Add(hn::Mul(a_i, hn::Load(d, b.wiy + k)), hn::Mul(a_j, hn::Load(d, b.wjy + k)));
        const auto wz = hn::Add(hn::Mul(a_i, hn::Load(d, b.wiz + k)), hn::Mul(a_j, hn::Load(d, b.wjz + k)));
        const auto ux = hn::Add(vx, hn::Sub(hn::Mul(wy, nz), hn::Mul(wz, ny)));
        const auto uy = hn::Add(vy, hn::Sub(hn::Mul(wz, nx), hn::Mul(wx, nz)));
        const auto uz = hn::Add(vz, hn::Sub(hn::Mul(wx, ny), hn::Mul(wy, nx)));
        const auto slip_along = hn::Add(hn::Add(hn::Mul(ux, nx), hn::Mul(uy, ny)), hn::Mul(uz, nz));
        sx = hn::Add(sx, hn::Mul(dt, hn::Sub(ux, hn::Mul(slip_along, nx))));
        sy = hn::Add(sy, hn::Mul(dt, hn::Sub(uy, hn::Mul(slip_along, ny))));
        sz = hn::Add(sz, hn::Mul(dt, hn::Sub(uz, hn::Mul(slip_along, nz))));
      }
      tx = hn::Mul(minus_tangential_stiffness, sx);
      ty = hn::Mul(minus_tangential_stiffness, sy);
      tz = hn::Mul(minus_tangential_stiffness, sz);
      const auto magnitude_sq = hn::Add(hn::Add(hn::Mul(tx, tx), hn::Mul(ty, ty)), hn::Mul(tz, tz));
      const auto slides = hn::Gt(magnitude_sq, hn::Mul(bound, bound));
      const auto cap = hn::Div(bound, hn::Sqrt(magnitude_sq));
      const auto capped_x = hn::Mul(tx, cap);
      const auto capped_y = hn::Mul(ty, cap);
      const auto capped_z = hn::Mul(tz, cap);
      sx = hn::IfThenElse(slides, hn::Div(capped_x, minus_tangential_stiffness), sx);
      sy = hn::IfThenElse(slides, hn::Div(capped_y, minus_tangential_stiffness), sy);
      sz = hn::IfThenElse(slides, hn::Div(capped_z, minus_tangential_stiffness), sz);
      // Without friction active the contact's tangential force is zero (and its spring is
      // forgotten: the caller's part, from the state).
      tx = hn::IfThenElseZero(active, hn::IfThenElse(slides, capped_x, tx));
      ty = hn::IfThenElseZero(active, hn::IfThenElse(slides, capped_y, ty));
      tz = hn::IfThenElseZero(active, hn::IfThenElse(slides, capped_z, tz));
      hn::Store(sx, d, b.sx + k);
      hn::Store(sy, d, b.sy + k);
      hn::Store(sz, d, b.sz + k);
      hn::Store(hn::IfThenElseZero(active, hn::IfThenElse(slides, hn::Set(d, 2.0), hn::Set(d, 1.0))), d, b.state + k);
      // n x F_t: the torques are a_i and a_j times it.
      hn::Store(hn::Sub(hn::Mul(ny, tz), hn::Mul(nz, ty)), d, b.cx + k);
      hn::Store(hn::Sub(hn::Mul(nz, tx), hn::Mul(nx, tz)), d, b.cy + k);
      hn::Store(hn::Sub(hn::Mul(nx, ty), hn::Mul(ny, tx)), d, b.cz + k);
    }
    hn::Store(hn::Sub(tx, hn::Mul(normal_force, nx)), d, b.fx + k);
    hn::Store(hn::Sub(ty, hn::Mul(normal_force, ny)), d, b.fy + k);
    hn::Store(hn::Sub(tz, hn::Mul(normal_force, nz)), d, b.fz + k);
  }
}

}  // namespace thicket::physics::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace thicket::physics {
namespace {
// The compiled targets whose instruction sets (Highway's HWY_TARGET_STR_* of each, less F16C,
// PCLMUL and AES) the CPU and its operating system support, widest first.
std::vector<PairKernelsTarget> runnable_targets() {
  const bool sse4 =
      __builtin_cpu_supports("ssse3") && __builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2");
  const bool avx2 = sse4 && __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                    __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("fma");
  const bool avx3 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                    __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  std::vector<PairKernelsTarget> targets;
#if HWY_TARGETS & HWY_AVX3
  if (avx3) targets.push_back({"AVX3", &N_AVX3::FullLubricationKernel, &N_AVX3::NormalLubricationKernel, &N_AVX3::ContactKernel});
#endif
#if HWY_TARGETS & HWY_AVX2
  if (avx2) targets.push_back({"AVX2", &N_AVX2::FullLubricationKernel, &N_AVX2::NormalLubricationKernel, &N_AVX2::ContactKernel});
#endif
#if HWY_TARGETS & HWY_SSE4
  if (sse4) targets.push_back({"SSE4", &N_SSE4::FullLubricationKernel, &N_SSE4::NormalLubricationKernel, &N_SSE4::ContactKernel});
#endif
  // The compiler's baseline (no flags: Highway's portable scalar target), always runnable.
  targets.push_back({hwy::TargetName(HWY_STATIC_TARGET), &HWY_STATIC_DISPATCH(FullLubricationKernel),
                     &HWY_STATIC_DISPATCH(NormalLubricationKernel), &HWY_STATIC_DISPATCH(ContactKernel)});
  (void)avx3;
  (void)avx2;
  (void)sse4;
  return targets;
}

// Finite inputs in the lanes past the last pair up to the next multiple of 8 (the widest
// target's lanes): they are computed and thrown away.
void pad_lanes(std::size_t count, double* distance, std::initializer_list<double*> lanes) {
  for (std::size_t k = count; k < pair_batch_size && k % 8 != 0; ++k) {
    distance[k] = 1.0;
    for (double* lane : lanes) lane[k] = 0.0;
  }
}

const PairKernelsTarget& chosen_target() {
  static const PairKernelsTarget chosen = runnable_targets().front();  // the CPU does not change
  return chosen;
}
}  // namespace

void pad_lanes(LubricationBatch& b, std::size_t count) {
  pad_lanes(count, b.distance,
            {b.rx, b.ry, b.rz, b.vx, b.vy, b.vz, b.wix, b.wiy, b.wiz, b.wjx, b.wjy, b.wjz, b.normal, b.shear, b.pump_i,
             b.pump_j, b.rotation_i, b.rotation_j, b.rotation_ij, b.whole});
}

void full_lubrication_kernel(LubricationBatch& batch, std::size_t count) {
  pad_lanes(batch, count);
  chosen_target().full_lubrication(batch, count);
}

void normal_lubrication_kernel(LubricationBatch& batch, std::size_t count) {
  pad_lanes(batch, count);
  chosen_target().normal_lubrication(batch, count);
}

void contact_kernel(const ContactLaw& law, ContactBatch& batch, std::size_t count) {
  pad_lanes(count, batch.distance,
            {batch.rx, batch.ry, batch.rz, batch.touching, batch.vx, batch.vy, batch.vz, batch.damping, batch.a_i,
             batch.a_j, batch.wix, batch.wiy, batch.wiz, batch.wjx, batch.wjy, batch.wjz, batch.sx, batch.sy, batch.sz,
             batch.held});
  chosen_target().contact(law, batch, count);
}

const char* pair_kernels_target() { return chosen_target().target; }

std::vector<PairKernelsTarget> runnable_pair_kernels() { return runnable_targets(); }
}  // namespace thicket::physics
#endif
