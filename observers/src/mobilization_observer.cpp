#include "thicket/observers/mobilization_observer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "thicket/observers/undefined_value.hpp"

namespace thicket::observers {

MobilizationCounts count_mobilization(std::span<const ContactRecord> contacts, const FrictionLaw& law,
                                      double tolerance) {
  MobilizationCounts counts;
  counts.contacts = contacts.size();
  for (const ContactRecord& c : contacts) {
    // |F^C_n| with the dashpot, the load the contact term bounds F_t with (docs/physics.md).
    const double load = std::abs(c.normal_contact);
    if (law.active(load)) {
      ++counts.frictional;
      // The tolerance absorbs the rounding of the cap's rescaling F_t -> cap F_t/|F_t|.
      if (c.tangential.norm() >= (1.0 - tolerance) * law.bound(load)) ++counts.mobilized;
    }
    if (c.state == ContactState::sticking) ++counts.sticking;
    if (c.state == ContactState::sliding) ++counts.sliding;
  }
  return counts;
}

ComponentInfo MobilizationObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "mobilization",
      "Fractions of contacts with friction active (CLM: |F_n| > F_CLM) and at the Coulomb limit "
      "(mobilized); needs forces.contact, whose friction, critical_load and cap it reads.");
  schema->add(declare("tolerance", ParameterType::real,
                      "a frictional contact is mobilized when |F_t| >= (1 - tolerance) x its Coulomb cap")
                  .defaults_to("1e-6")
                  .at_least(0.0)
                  .less_than(1.0));
  return {"mobilization", schema->doc(), schema, {"contact"}};
}

MobilizationObserver::MobilizationObserver(const Settings& params) : tolerance_(params.real("tolerance")) {}

void MobilizationObserver::begin_run(const RunInfo& run, Sink& sink) {
  if (!run.model.friction) {
    throw std::runtime_error(
        "mobilization observer: the model has no contact term, so there is no Coulomb limit to measure against "
        "(add forces.contact or remove the observer)");
  }
  law_ = run.model.friction;
  sink.set_attribute("friction", law_->friction);
  sink.set_attribute("critical_load", law_->critical_load);
  sink.set_attribute("cap", friction_cap_name(law_->cap));
  sink.set_attribute("tolerance", tolerance_);
}

void MobilizationObserver::write_onset_stress(const SnapshotView& snapshot, Sink& sink) const {
  const std::span<const double> radii = snapshot.radii();
  if (!(law_->critical_load > 0.0) || radii.empty()) return;
  // sigma* = F_CLM/(1.5 pi d_s^2), d_s the smallest diameter (physics.md, the paper after Mari et al. 2014).
  const double smallest_diameter = 2.0 * *std::min_element(radii.begin(), radii.end());
  sink.set_attribute("smallest_diameter", smallest_diameter);
  sink.set_attribute("onset_stress",
                     law_->critical_load / (1.5 * std::numbers::pi * smallest_diameter * smallest_diameter));
}

void MobilizationObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  if (!law_) throw std::logic_error("MobilizationObserver::observe before begin_run");
  if (first_snapshot_) {
    write_onset_stress(snapshot, sink);
    first_snapshot_ = false;
  }
  const MobilizationCounts counts = count_mobilization(snapshot.contacts(), *law_, tolerance_);
  statistics_.record(sink, "contacts", static_cast<double>(counts.contacts));
  // Fractions of no contacts are undefined: NaN in the series, left out of the steady means.
  const double all = counts.contacts > 0 ? static_cast<double>(counts.contacts) : std::numeric_limits<double>::quiet_NaN();
  record_if_defined(statistics_, sink, "frictional_fraction", static_cast<double>(counts.frictional) / all);
  record_if_defined(statistics_, sink, "mobilized_fraction", static_cast<double>(counts.mobilized) / all);
  record_if_defined(statistics_, sink, "sticking_fraction", static_cast<double>(counts.sticking) / all);
  record_if_defined(statistics_, sink, "sliding_fraction", static_cast<double>(counts.sliding) / all);
}

void MobilizationObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  statistics_.write(sink, summary, prefix);
}

void MobilizationObserver::write_checkpoint(Sink& state) const {
  write_value(state, "first_snapshot", std::int64_t{first_snapshot_ ? 1 : 0});
  statistics_.write_checkpoint(state.group("statistics"));
}

void MobilizationObserver::read_checkpoint(const StateReader& state) {
  first_snapshot_ = state.integer("first_snapshot") != 0;
  statistics_.read_checkpoint(state.group("statistics"));
}

}  // namespace thicket::observers
