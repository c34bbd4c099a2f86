#include "thicket/observers/rheology_observer.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "thicket/observers/undefined_value.hpp"

namespace thicket::observers {

ComponentInfo RheologyObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "rheology",
      "Stress tensor by part (contact, lubrication, stresslet, solvent, kinetic, total), relative viscosity "
      "eta_s and its parts, N1, N2, particle pressure, largest and mean overlap / d_s.");
  return {"rheology", schema->doc(), schema};
}

RheologyObserver::RheologyObserver(const Settings& params) { (void)params; }

std::array<double, 6> symmetric_components(const Mat3& tensor) {
  return {tensor(0, 0), tensor(1, 1), tensor(2, 2), tensor(0, 1), tensor(0, 2), tensor(1, 2)};
}

OverlapFigures overlap_figures(std::span<const ContactRecord> contacts, std::span<const double> radii) {
  OverlapFigures figures;
  if (contacts.empty()) {
    figures.mean = std::numeric_limits<double>::quiet_NaN();
    return figures;
  }
  if (radii.empty()) throw std::invalid_argument("overlap_figures: contacts without particle radii");
  const double small_diameter = 2.0 * *std::min_element(radii.begin(), radii.end());
  double sum = 0.0;
  for (const ContactRecord& c : contacts) {
    figures.max = std::max(figures.max, c.overlap);
    sum += c.overlap;
  }
  figures.max /= small_diameter;
  figures.mean = sum / static_cast<double>(contacts.size()) / small_diameter;
  return figures;
}

void RheologyObserver::begin_run(const RunInfo& run, Sink& sink) {
  sink.set_attribute("shear_rate", run.model.shear_rate);
  sink.write_text("stress_components", "xx, yy, zz, xy, xz, yz (the symmetric tensor's upper triangle)");
}

void RheologyObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  const StressParts& parts = snapshot.stress();
  const Mat3 total = parts.total();
  const std::array<std::pair<std::string, const Mat3*>, 6> named_parts{{{"contact", &parts.contact},
                                                                         {"lubrication", &parts.lubrication},
                                                                         {"stresslet", &parts.stresslet},
                                                                         {"solvent", &parts.solvent},
                                                                         {"kinetic", &parts.kinetic},
                                                                         {"total", &total}}};
  for (const auto& [part, tensor] : named_parts) {
    statistics_.record_row(sink, "stress_" + part, symmetric_components(*tensor), symmetric_component_names);
  }
  // A plugin force term's part under its own name (stress_<term>, eta_s_<term>).
  for (const auto& [term, tensor] : parts.other_terms) {
    statistics_.record_row(sink, "stress_" + term, symmetric_components(tensor), symmetric_component_names);
  }
  // Stress in units of eta_f * gdot: eta_s = sigma_xy / (eta_f gdot) (physics.md). Without
  // flow there is no viscosity to report.
  const ModelView& model = snapshot.model();
  const double scale = model.fluid_viscosity * model.shear_rate;
  if (scale > 0.0) {
    statistics_.record(sink, "eta_s", total(0, 1) / scale);
    for (const auto& [part, tensor] : named_parts) {
      if (part != "total") statistics_.record(sink, "eta_s_" + part, (*tensor)(0, 1) / scale);
    }
    for (const auto& [term, tensor] : parts.other_terms) statistics_.record(sink, "eta_s_" + term, tensor(0, 1) / scale);
  }
  statistics_.record(sink, "shear_stress", total(0, 1));
  statistics_.record(sink, "N1", total(0, 0) - total(1, 1));
  statistics_.record(sink, "N2", total(1, 1) - total(2, 2));
  // Particle pressure: minus a third of the trace of the particle stress, everything but the
  // solvent part (stress is positive in tension, docs/physics.md).
  const Mat3 particle = total - parts.solvent;
  statistics_.record(sink, "particle_pressure", -particle.trace() / 3.0);
  const OverlapFigures overlaps = overlap_figures(snapshot.contacts(), snapshot.radii());
  statistics_.record(sink, "max_overlap", overlaps.max);
  // Without contacts the mean overlap is undefined: NaN in the series, left out of the mean.
  record_if_defined(statistics_, sink, "mean_overlap", overlaps.mean);
}

void RheologyObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  statistics_.write(sink, summary, prefix);
}

void RheologyObserver::write_checkpoint(Sink& state) const { statistics_.write_checkpoint(state); }

void RheologyObserver::read_checkpoint(const StateReader& state) { statistics_.read_checkpoint(state); }

}  // namespace thicket::observers
