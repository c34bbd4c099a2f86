// SnapshotView: what it holds it hands out, what it was not given it refuses, naming the need.
#include "thicket/framework/snapshot.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace thicket {
namespace {

// The message a view gives for data of `need` it does not hold; a test failure if none.
std::string refusal(const SnapshotView& view, Need need) {
  try {
    switch (need) {
      case Need::positions: (void)view.positions(); break;
      case Need::velocities: (void)view.velocities(); break;
      case Need::contacts: (void)view.contacts(); break;
      case Need::stress: (void)view.stress(); break;
      case Need::near_contacts: (void)view.near_contacts(); break;
    }
  } catch (const UnrequestedSnapshotData& error) {
    EXPECT_EQ(error.need(), need);
    return error.what();
  }
  ADD_FAILURE() << "no refusal for " << Needs(need).describe();
  return {};
}

struct Particles {
  std::vector<std::uint64_t> ids{7, 8, 9};
  std::vector<double> radii{0.5, 0.7, 0.5};
  std::vector<std::uint8_t> species{0, 1, 0};
  std::vector<Vec3> positions{Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3)};
  std::vector<Vec3> velocities{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  std::vector<Vec3> spins{Vec3::Zero(), Vec3::Zero(), Vec3::Ones()};
  std::vector<ContactRecord> contacts{ContactRecord{.i = 0, .j = 1, .overlap = 0.01}};
  StressParts stress;
};

TEST(SnapshotView, AskingForDataThatWasNotRequestedNamesTheMissingNeed) {
  const Particles p;
  SnapshotView view;
  view.set_particles(p.ids, p.radii, p.species);
  // The particles are always there; nothing else was given.
  EXPECT_EQ(view.particle_count(), 3u);
  EXPECT_EQ(view.radii()[1], 0.7);
  EXPECT_EQ(view.species()[1], 1);
  EXPECT_TRUE(view.provided().empty());
  EXPECT_EQ(refusal(view, Need::positions),
            "snapshot: positions were not requested (the observer's needs() lacks Need::positions)");
  EXPECT_EQ(refusal(view, Need::velocities),
            "snapshot: velocities (translational and angular) were not requested (the observer's needs() lacks "
            "Need::velocities)");
  EXPECT_THROW((void)view.angular_velocities(), UnrequestedSnapshotData);
  EXPECT_EQ(refusal(view, Need::contacts),
            "snapshot: contacts were not requested (the observer's needs() lacks Need::contacts)");
  EXPECT_EQ(refusal(view, Need::near_contacts),
            "snapshot: near contacts were not requested (the observer's needs() lacks Need::near_contacts)");
  EXPECT_EQ(refusal(view, Need::stress),
            "snapshot: the stress was not requested (the observer's needs() lacks Need::stress)");
  // A logic_error: the observer's mistake, not the run's.
  EXPECT_THROW((void)view.positions(), std::logic_error);
}

TEST(SnapshotView, HandsOutWhatItWasGiven) {
  const Particles p;
  SnapshotView view;
  view.set_particles(p.ids, p.radii, p.species);
  view.set_positions(p.positions);
  view.set_velocities(p.velocities, p.spins);
  view.set_contacts(p.contacts);
  view.set_near_contacts({});  // none, but asked for: an empty list, not a refusal
  view.set_stress(p.stress);
  EXPECT_TRUE(view.provided().contains(Need::positions | Need::velocities | Need::contacts | Need::near_contacts |
                                       Need::stress));
  EXPECT_EQ(view.positions()[2], Vec3(3, 3, 3));
  EXPECT_EQ(view.velocities()[1], Vec3(0, 1, 0));
  EXPECT_EQ(view.angular_velocities()[2], Vec3::Ones());
  ASSERT_EQ(view.contacts().size(), 1u);
  EXPECT_EQ(view.contacts()[0].j, 1u);
  EXPECT_TRUE(view.near_contacts().empty());
  EXPECT_EQ(&view.stress(), &p.stress);
}

TEST(SnapshotView, ARestrictedViewRefusesWhatItsNeedsLeaveOut) {
  // What the scheduler hands each observer: only its own needs of the shared snapshot.
  const Particles p;
  SnapshotView view;
  view.set_particles(p.ids, p.radii, p.species);
  view.set_positions(p.positions);
  view.set_contacts(p.contacts);
  const SnapshotView contacts_only = view.restricted_to(Need::contacts | Need::stress);
  EXPECT_EQ(contacts_only.provided().bits(), Needs(Need::contacts).bits());  // stress was never there
  EXPECT_EQ(contacts_only.contacts().size(), 1u);
  EXPECT_EQ(contacts_only.particle_count(), 3u);
  EXPECT_EQ(refusal(contacts_only, Need::positions),
            "snapshot: positions were not requested (the observer's needs() lacks Need::positions)");
  EXPECT_EQ(refusal(contacts_only, Need::stress),
            "snapshot: the stress was not requested (the observer's needs() lacks Need::stress)");
  EXPECT_EQ(view.positions().size(), 3u);  // the original keeps everything
}

TEST(SnapshotView, PerParticleArraysMustMatchTheParticles) {
  const Particles p;
  SnapshotView view;
  const std::vector<double> two_radii{0.5, 0.5};
  EXPECT_THROW(view.set_particles(p.ids, two_radii, p.species), std::invalid_argument);
  EXPECT_EQ(view.particle_count(), 0u);  // a refused call changes nothing
  view.set_particles(p.ids, p.radii, p.species);
  const std::vector<Vec3> two{Vec3::Zero(), Vec3::Zero()};
  EXPECT_THROW(view.set_positions(two), std::invalid_argument);
  EXPECT_FALSE(view.has(Need::positions));
  EXPECT_THROW(view.set_velocities(p.velocities, two), std::invalid_argument);
  EXPECT_FALSE(view.has(Need::velocities));
}

TEST(SnapshotView, CarriesTheModelItIsGiven) {
  SnapshotView view;
  EXPECT_FALSE(view.has_model());
  EXPECT_THROW((void)view.model(), std::logic_error);
  ModelView model;
  model.shear_rate = 0.5;
  model.friction = FrictionLaw{.friction = 0.5, .critical_load = 1.0, .cap = FrictionCap::reduced};
  model.force_terms = {"contact", "drag"};
  view.set_model(model);
  EXPECT_EQ(view.model().shear_rate, 0.5);
  EXPECT_TRUE(view.model().has_force_term("drag"));
  EXPECT_FALSE(view.model().has_force_term("lubrication"));
  EXPECT_TRUE(view.restricted_to(Needs()).has_model());
}

TEST(FrictionLaw, TheCriticalLoadModelAndBothCaps) {
  const FrictionLaw full{.friction = 0.5, .critical_load = 1.0};
  EXPECT_FALSE(full.active(0.5));
  EXPECT_FALSE(full.active(1.0));  // |F_n| > F_CLM is strict
  EXPECT_TRUE(full.active(1.5));
  EXPECT_DOUBLE_EQ(full.bound(3.0), 1.5);
  const FrictionLaw reduced{.friction = 0.5, .critical_load = 1.0, .cap = FrictionCap::reduced};
  EXPECT_DOUBLE_EQ(reduced.bound(3.0), 1.0);
  EXPECT_EQ(friction_cap_name(reduced.cap), "reduced");
  EXPECT_EQ(friction_cap_name(full.cap), "full");
  const FrictionLaw none{};
  EXPECT_FALSE(none.frictional());
  EXPECT_FALSE(none.active(10.0));  // mu = 0: never active, whatever the load
}

}  // namespace
}  // namespace thicket
