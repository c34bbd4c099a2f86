#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "thicket/physics/force_term.hpp"
#include "thicket/physics/implicit_squeeze.hpp"
#include "thicket/physics/lubrication_resistance.hpp"
#include "thicket/physics/pair_force_buffers.hpp"

namespace thicket::physics {

// How the step takes the pairs' normal resistance, -(S (+ X))(v_ij . n) n (docs/physics.md).
enum class SqueezeStep {
  explicit_,  // at the half-step velocities, as every other velocity-dependent force: dt < tau_v/2
  implicit,   // at the next half-step velocities, solved for (solve_squeeze): no limit from tau_v
};

struct LubricationParameters {
  LubricationModel model = LubricationModel::normal;
  double viscosity = 1.0;  // eta_f
  // Gaps in units of the pair's mean radius abar = (a_i + a_j)/2: h_min = gap_min abar
  // regularises the singularity, h_max = gap_max abar is where the force is cut to zero.
  double gap_min = 1e-3;
  double gap_max = 0.05;
  SqueezeStep squeeze = SqueezeStep::explicit_;
  // The implicit squeeze's conjugate gradients stop at |residual| <= tolerance |impulse|.
  double squeeze_tolerance = 1e-8;
};

// One pair within reach at the last evaluation.
struct LubricatedPair {
  std::uint32_t i = 0;  // i < j
  std::uint32_t j = 0;
  Vec3 branch = Vec3::Zero();      // r_ij = x_j - x_i through the pair's Lees-Edwards image
  Vec3 force_on_i = Vec3::Zero();  // F^L_i; the force on j is exactly -F^L_i
  bool touching = false;           // |r| < a_i + a_j, decided exactly as ContactForce decides it
};

// Pairwise lubrication, the leading singular Jeffrey-Onishi terms (docs/physics.md,
// "Lubrication"), acting for h < h_max = gap_max abar, overlaps included, with
// h_eff = max(h, gap_min abar). With n = r_ij/|r_ij| and v_ij = v_i - v_j (j's image velocity):
//   normal: F^L_i = -S (v_ij . n) n,  S = 6 pi eta (a_i a_j/(a_i + a_j))^2 / h_eff;
//   full:   F^L_i = -(S + X)(v_ij . n) n - Y^A (I - nn).v_ij + Y^B_11 (omega_i x n) + Y^B_21 (omega_j x n),
//           T^L_i = -Y^B_11 (v_ij x n) - (I - nn).(Y^C_11 omega_i + Y^C_12 omega_j),
//           T^L_j the same with i and j swapped (n -> -n, beta -> 1/beta).
// F^L_j = -F^L_i exactly (the pair force is computed once); the torques are not opposite.
class LubricationForce final : public ForceTerm, public TouchingPairRider {
 public:
  // `largest_radius`: a_max of the scene, so that pair_reach() = gap_max a_max covers every pair.
  LubricationForce(const LubricationParameters& parameters, double largest_radius);

  [[nodiscard]] std::string_view name() const override { return "lubrication"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return reach_; }
  [[nodiscard]] std::optional<double> suspending_fluid_viscosity() const override { return parameters_.viscosity; }
  // tau_v of every species pair (inputs.species), at h_min with the model's squeeze.
  // With the implicit squeeze the step is not limited by tau_v (only, in `full`, by the
  // explicit rest's shear and rotation times).
  void describe_timescales(TimescaleInputs& inputs) const override {
    inputs.lubrication = LubricationTimescaleInputs{parameters_.viscosity, parameters_.gap_min,
                                                    parameters_.model == LubricationModel::full, implicit()};
  }
  // With the implicit squeeze: everything but the squeeze (the `full` model's rest; nothing in
  // `normal`), and the pairs of the squeeze, which add_implicit_forces solves for.
  void add_forces(const ForceContext& context, ParticleSystem& particles) override;
  [[nodiscard]] bool has_implicit_forces() const override { return implicit(); }
  void add_implicit_forces(const ForceContext& context, ParticleSystem& particles) override;
  // The touching pairs and the others can be evaluated apart (multiple time steps), the
  // touching ones also inside the contact term's loop; not with the implicit squeeze.
  [[nodiscard]] bool splits_at_contact() const override { return !implicit(); }
  [[nodiscard]] TouchingPairRider* touching_rider() override { return implicit() ? nullptr : this; }
  void begin_touching(const ForceContext& context, const ParticleSystem& particles, std::size_t threads) override;
  void add_touching(const ParticleSystem& particles, const TouchingPairGeometry& pair, Vec3* force, Vec3* torque,
                    int thread) override;
  // No memory between steps (the pairs of an evaluation are found anew at the next) but, with
  // the implicit squeeze, the solve's first guess and its iteration counts, which the
  // checkpoint carries so that a resumed run solves bitwise as the uninterrupted one.
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state, const ParticleSystem& particles) const override;
  void read_checkpoint(const StateReader& state) override;
  // sigma^L = (1/V) sum_pairs sym(r_ij (x) F^L_i), the convention of ContactForce::add_stress.
  void add_stress(const ForceContext& context, const ParticleSystem& particles,
                  StressParts& stress) const override;
  // Sets ContactRecord::normal_lubrication = -(F^L_i . n) on the records of touching pairs.
  void annotate_contacts(std::vector<ContactRecord>& contacts) const override;
  // The pairs at 0 <= h < h_min = gap_min abar (not touching), normal_lubrication = -(F^L_i . n).
  void describe_near_contacts(const ParticleSystem& particles, std::vector<ContactRecord>& near) const override;

  [[nodiscard]] const LubricationParameters& parameters() const { return parameters_; }
  // The implicit squeeze's last solve (zero iterations with the explicit one).
  [[nodiscard]] const SqueezeSolve& last_squeeze_solve() const { return last_solve_; }
  [[nodiscard]] std::int64_t largest_squeeze_iterations() const { return largest_iterations_; }
  // With the implicit squeeze: the conjugate gradients' iterations, largest so far and last.
  [[nodiscard]] std::vector<std::pair<std::string, double>> figures() const override;
  // Throws SimulationError if the implicit squeeze's last solve did not converge.
  void check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const override;
  // The pairs within reach at the last add_forces, in pair order.
  [[nodiscard]] std::vector<LubricatedPair> pairs() const;

 private:
  // Pairs [begin, end): one thread's share, adding into `force` and `torque`: the part
  // `touching` here, the others in add_range_in_lanes.
  void add_range(const ForceContext& context, const ParticleSystem& particles, std::size_t begin, std::size_t end,
                 Vec3* force, Vec3* torque, std::vector<LubricatedPair>& lubricated) const;
  // The whole model or its part `apart`, the forces (and torques) in SIMD lanes.
  void add_range_in_lanes(const ForceContext& context, const ParticleSystem& particles, std::size_t begin,
                          std::size_t end, Vec3* force, Vec3* torque, std::vector<LubricatedPair>& lubricated) const;
  // A touching pair's normal resistance (at h_min), added to both spheres; returns F^L_i.
  Vec3 add_touching_pair_force(const ParticleSystem& particles, const TouchingPairGeometry& pair, Vec3* force) const;
  [[nodiscard]] bool implicit() const { return parameters_.squeeze == SqueezeStep::implicit; }
  // The squeeze's pairs within reach (the implicit squeeze), in pair order, and their records.
  void collect_squeezed_pairs(const ForceContext& context, const ParticleSystem& particles);
  // Every pair of the last evaluation of each part, in pair order within a part.
  template <class Visit>
  void for_each_pair(Visit&& visit) const {
    for (const auto& part : pairs_) {
      for (const auto& list : part) {
        for (const LubricatedPair& pair : list.value) visit(pair);
      }
    }
  }

  // The pairs whose records carry the normal force: every pair's, or with the implicit squeeze
  // the squeeze's alone (the rest of `full` is normal to n).
  template <class Visit>
  void for_each_normal_pair(Visit&& visit) const {
    if (!implicit()) {
      for_each_pair(visit);
      return;
    }
    for (const auto& list : pairs_[1]) {
      for (const LubricatedPair& pair : list.value) visit(pair);
    }
  }

  // The gap-free part of each pair of sizes' resistances, computed once (not per pair and
  // step: ten divisions a pair), for the particles' species: entry s_i * species + s_j, valid
  // for a pair whose radii are those of its species (checked per pair; any other pair is
  // computed directly). Remade at every new neighbour list.
  void prepare_coefficients(const ForceContext& context, const ParticleSystem& particles);
  std::vector<double> species_radius_;
  std::vector<LubricationCoefficients> coefficients_;
  // The resistances at the regularised gap h_min, where every touching pair and every pair
  // closer than h_min is (the same for all of them: the contacts' dashpot).
  std::vector<LubricationResistance> at_gap_min_;
  std::int64_t coefficients_generation_ = -1;
  bool keep_records_ = true;  // of the touching pairs riding the contact loop

  LubricationParameters parameters_;
  double reach_;
  // The pairs of the last evaluation, per thread (thread order is pair order): [0] of the whole
  // list or of its pairs apart, [1] of its touching pairs when they were evaluated on their own,
  // or, with the implicit squeeze, [0] the rest of `full` and [1] the squeeze.
  std::array<std::vector<ThreadLocal<std::vector<LubricatedPair>>>, 2> pairs_;
  // The implicit squeeze: its pairs (parallel to pairs_[1]'s one list), the solved velocities.
  std::vector<SqueezedPair> squeezed_;
  std::vector<Vec3> solved_velocity_;
  // The last solve's w - v, the next one's first guess while the neighbour list is the same one
  // (dropped at a build: conservative, since the particles keep their order through a run and a
  // guess only costs or saves iterations).
  std::vector<Vec3> last_change_;
  std::int64_t last_change_generation_ = -1;
  SqueezeSolve last_solve_;
  std::int64_t largest_iterations_ = 0;
};

}  // namespace thicket::physics
