#pragma once
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "thicket/framework/snapshot.hpp"
#include "thicket/physics/blow_up_guard.hpp"
#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/neighbour_list.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// What a force term sees when it evaluates: the box (offset at the current time) and, when
// any pair term is present, the neighbour pairs (empty otherwise).
struct ForceContext {
  const LeesEdwardsBox& box;
  std::span<const NeighbourPair> pairs;
  double timestep = 0.0;
};

// One interaction of the model (contact, drag, next: lubrication), built only when the scene
// names it. The module sums the terms in the order the scene lists them.
class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  ForceTerm() = default;
  ForceTerm(const ForceTerm&) = delete;
  ForceTerm& operator=(const ForceTerm&) = delete;

  [[nodiscard]] virtual std::string_view name() const = 0;
  // For a pair term, the largest surface gap h = |r| - a_i - a_j at which it acts (0 when it
  // acts only on overlapping pairs); nullopt for a one-body term, which needs no neighbours.
  [[nodiscard]] virtual std::optional<double> pair_reach() const = 0;
  // Adds the term's forces and torques at the current positions and (half-step) velocities.
  // Called once per step; the only place a term may update its own per-pair state.
  virtual void add_forces(const ForceContext& context, ParticleSystem& particles) = 0;
  // Adds the term's part of the stress for the state of the last add_forces; changes nothing.
  virtual void add_stress(const ForceContext& context, const ParticleSystem& particles,
                          StressParts& stress) const = 0;
  // Appends (or annotates) the contact records of the last add_forces; changes nothing.
  virtual void describe_contacts(std::vector<ContactRecord>& contacts) const { (void)contacts; }
  // Throws SimulationError if the last add_forces left something beyond its bound.
  virtual void check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const {
    (void)guard;
    (void)particles;
  }
};

}  // namespace thicket::physics
