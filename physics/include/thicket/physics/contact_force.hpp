#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "thicket/framework/friction_law.hpp"
#include "thicket/physics/contact_history.hpp"
#include "thicket/physics/force_term.hpp"
#include "thicket/physics/pair_force_buffers.hpp"
#include "thicket/physics/stiffness_rule.hpp"

namespace thicket::physics {

// Which Coulomb bound a frictional contact obeys (the framework's FrictionLaw holds the law).
using FrictionCap = thicket::FrictionCap;

struct ContactParameters {
  double stiffness = 1e4;  // k_n, force per overlap
  double damping = 0.0;    // gamma_n of the normal dashpot, force per normal relative speed
  // Instead of `damping`: the dashpot as a damping ratio zeta of each pair's own oscillator,
  // gamma_n = 2 zeta sqrt(m_eff k_n), m_eff = m_i m_j/(m_i + m_j), so that a pair's restitution
  // e = exp(-pi zeta/sqrt(1 - zeta^2)) stays what it is whatever k_n (0: no such dashpot).
  double damping_ratio = 0.0;
  // Instead of either: the dashpot per unit reduced mass g (1/time), gamma_n = g m_eff of each
  // pair, LAMMPS gran/hooke's gamma_n (0: no such dashpot).
  double damping_per_mass = 0.0;
  // k_t / k_n. 2/7 gives the tangential oscillation of two solid spheres the frequency of the
  // normal one (Silbert et al. 2001), so the contact time sets the time step for both.
  double tangential_ratio = 2.0 / 7.0;
  double friction = 0.0;       // mu; 0: frictionless, and no history is kept at all
  double critical_load = 0.0;  // F_CLM: friction acts only while |F_n| > F_CLM
  FrictionCap cap = FrictionCap::full;

  // The Coulomb law of friction, critical_load and cap, the one the force loop applies.
  [[nodiscard]] FrictionLaw friction_law() const { return {friction, critical_load, cap}; }
};

// One touching pair (gap h < 0) as of the last force evaluation.
struct Contact {
  std::uint32_t i = 0;  // i < j
  std::uint32_t j = 0;
  // r_ij = x_j - x_i + shift and the image of j the neighbour list holds the pair through
  // (relative to the positions as they move since the list's build, not wrapped since).
  MinimumImage separation;
  double overlap = 0.0;              // delta = -h > 0
  double normal_force = 0.0;         // -(F^C_i . n): positive when repulsive
  Vec3 tangential_force = Vec3::Zero();    // F^C_t on i (zero when frictionless)
  Vec3 tangential_stretch = Vec3::Zero();  // s, seen from i: F^C_t = -k_t s below the cap
  ContactState state = ContactState::frictionless;
};

// What the force loop keeps of a contact, 16 bytes (a whole Contact is 120, and at 1e5+
// spheres the step is bound by memory traffic): the pair's slot in the neighbour list, the
// normal force (it depends on the half-step velocity, so it cannot be recomputed later) and
// the state. The branch vector, overlap and tangential force follow from the positions, the
// pair list and the spring slot, none of which change before the next add_forces.
struct TouchingPair {
  std::uint32_t slot = 0;
  ContactState state = ContactState::frictionless;
  double normal_force = 0.0;
};

// The damping ratio zeta of a linear spring-dashpot whose half-oscillation ends at the
// restitution e: zeta = -ln e / sqrt(pi^2 + ln^2 e), and zeta = 1 (critical) for e = 0.
[[nodiscard]] double damping_ratio_of_restitution(double restitution);

// Hookean contact with an optional normal dashpot and Coulomb friction through a tangential
// spring with history (docs/physics.md, "Contacts"), with n = r_ij/|r_ij| (from i to j),
// v_ij = v_i - v_j (j's Lees-Edwards image velocity), forces on i:
//   F_n = -(k_n delta + gamma_n (v_ij . n)) n
//   v_t = (I - nn) [v_ij + (a_i omega_i + a_j omega_j) x n]     slip of i's surface over j's
//   s <- |s| P s/|P s| (P = I - nn);  s += v_t dt;  F_t = -k_t s   (Silbert et al. 2001,
//        as LAMMPS gran/hooke/history)
//   |F_t| > mu |F_n|  =>  F_t = mu |F_n| F_t/|F_t|, s = -F_t/k_t     (sliding)
//   T_i = a_i n x F_t,  T_j = a_j n x F_t;   F_j = -(F_n + F_t)
// The critical load model switches friction off (F_t = 0, s = 0) while |F_n| <= F_CLM.
// Velocities are those add_forces sees: the half-step velocities of velocity Verlet, with
// the positions (hence n) at the end of the step.
class ContactForce final : public ForceTerm, public AdjustableStiffness {
 public:
  // At and above `prefetch_from_particles` particles the pair loop asks the cache for the
  // j-side particle data and the springs some pairs ahead (same arithmetic, bitwise the same
  // forces): at 1e5-1e6 spheres those reads miss the caches and the prefetches double the
  // rate; at 1e3 they cost 8% (docs/benchmarks.md "Prefetching in the contact loop").
  static constexpr std::size_t default_prefetch_from_particles = 30000;
  // Which loop evaluates the touching pairs: in SIMD lanes (contact_kernel, the default), or
  // the scalar loop, which the lanes are tested against (bitwise alike).
  enum class Loop { lanes, scalar };
  explicit ContactForce(const ContactParameters& parameters,
                        std::size_t prefetch_from_particles = default_prefetch_from_particles,
                        Loop loop = Loop::lanes);

  [[nodiscard]] std::string_view name() const override { return "contact"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return 0.0; }
  void add_forces(const ForceContext& context, ParticleSystem& particles) override;
  // sigma^C = (1/V) sum_contacts sym(r_ij (x) F^C_i), F^C_i normal plus tangential: see
  // docs/physics.md of the project for why this is physics.md's -(1/V) sum r_ij (x) F_ij with
  // F_ij the force i exerts on j.
  void add_stress(const ForceContext& context, const ParticleSystem& particles,
                  StressParts& stress) const override;
  void describe_contacts(const ParticleSystem& particles, std::vector<ContactRecord>& contacts) const override;
  void check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const override;
  void release_pairs(const ForceContext& context, const ParticleSystem& particles) override;
  [[nodiscard]] std::vector<TangentialSpring> tangential_springs(const ParticleSystem& particles) const override;
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state, const ParticleSystem& particles) const override;
  void read_checkpoint(const StateReader& state) override;

  // Continues the springs of an earlier run (read from its /final/contacts); a pair not in
  // contact at the next evaluation drops its spring. Ignored (false) when frictionless.
  bool restore_tangential_springs(std::span<const TangentialSpring> springs) override;
  // k_n, the dashpot and the springs' stiffness as the step rule needs them.
  void describe_timescales(TimescaleInputs& inputs) const override;
  // Its pair loop calls ForceContext::riders for every touching pair.
  [[nodiscard]] bool carries_riders() const override { return true; }

  [[nodiscard]] double stiffness() const override { return parameters_.stiffness; }
  void set_stiffness(double stiffness) override;
  [[nodiscard]] OverlapSample overlap_sample(const ParticleSystem& particles) const override;
  // `stiffness: auto`: the module runs this rule on the term's k_n.
  void follow_rule(const StiffnessRuleSettings& rule) { rule_ = rule; }
  [[nodiscard]] std::optional<StiffnessRuleSettings> requested_rule() const override { return rule_; }

  [[nodiscard]] std::optional<FrictionLaw> friction_law() const override { return parameters_.friction_law(); }
  [[nodiscard]] const ContactParameters& parameters() const { return parameters_; }
  // The contacts of the last add_forces in pair order, for the particles it was given.
  [[nodiscard]] std::vector<Contact> contacts(const ParticleSystem& particles) const;
  [[nodiscard]] bool frictional() const { return parameters_.friction > 0.0; }

 private:
  // The contacts of pairs [begin, end), adding forces and torques into `force` and `torque`
  // (one thread's share).
  // `prefetch`: ask the cache for the j-side particle data and the springs some pairs ahead.
  template <bool prefetch>
  void add_range(const ForceContext& context, const ParticleSystem& particles, std::size_t begin, std::size_t end,
                 Vec3* force, Vec3* torque, std::vector<TouchingPair>& touching, std::optional<std::size_t>& deepest,
                 int thread);
  // The same with the touching pairs' forces and friction in SIMD lanes (contact_kernel), in
  // batches, each pair's results (and the riders' terms) then added in pair order: the same bits.
  template <bool prefetch>
  void add_range_in_lanes(const ForceContext& context, const ParticleSystem& particles, std::size_t begin,
                          std::size_t end, Vec3* force, Vec3* torque, std::vector<TouchingPair>& touching,
                          std::optional<std::size_t>& deepest, int thread);
  // Steps (1)-(4) of the tangential spring of the contact in slot `slot` (pair i, j), adding
  // its torques; returns the tangential force on i and sets the contact's state.
  Vec3 apply_friction(const ForceContext& context, const ParticleSystem& particles, std::size_t slot,
                      std::uint32_t i, std::uint32_t j, const Vec3& n, const Vec3& v_ij, double normal_force,
                      Vec3* torque, ContactState& state);
  // Keys the nonzero springs of the slots of `pairs` by particle ids, into `into` (replacing
  // what it held).
  void keep_held_springs(std::span<const NeighbourPair> pairs, const ParticleSystem& particles,
                         ContactHistory& into) const;
  // The whole record of one kept contact.
  [[nodiscard]] Contact expand(const TouchingPair& touching, const ParticleSystem& particles) const;
  // Makes the per-pair springs match context.pairs: after a rebuild (or a restore) they are
  // found again, by particle ids, in the springs release_pairs (or restore_tangential_springs) kept.
  void attach_springs(const ForceContext& context, const ParticleSystem& particles);

  ContactParameters parameters_;
  double tangential_stiffness_;  // k_t
  std::size_t prefetch_from_particles_;
  Loop loop_;
  std::optional<StiffnessRuleSettings> rule_;
  // The contacts found by each thread at the last add_forces; thread order is pair order.
  std::vector<ThreadLocal<std::vector<TouchingPair>>> contacts_;
  // Per thread, the contact with the largest overlap relative to its smaller diameter, for the
  // guard (an index into that thread's contacts).
  std::vector<ThreadLocal<std::optional<std::size_t>>> deepest_;
  PairFrame frame_;  // the frame of the last add_forces
  // The tangential springs, one slot per listed pair (frictional terms only): the stretch and
  // whether it is nonzero, so that a pair that stops touching is reset only once.
  std::vector<Vec3> stretch_;
  std::vector<std::uint8_t> spring_held_;
  std::span<const NeighbourPair> slot_pairs_;  // the pairs the slots belong to
  std::int64_t slot_generation_ = -1;
  // The springs keyed by ids while no pair list holds them (restored, or released for a rebuild).
  ContactHistory detached_;
  bool springs_detached_ = false;
};

}  // namespace thicket::physics
