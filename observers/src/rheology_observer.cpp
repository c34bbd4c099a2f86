#include "thicket/observers/rheology_observer.hpp"

#include <array>

namespace thicket::observers {

ComponentInfo RheologyObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "rheology", "Stress tensor and its parts, relative viscosity eta_s, N1, N2 and particle pressure.");
  return {"rheology", schema->doc(), schema};
}

RheologyObserver::RheologyObserver(const Settings& params) { (void)params; }

void RheologyObserver::begin_run(const RunInfo& run, Sink& sink) {
  sink.set_attribute("shear_rate", run.shear_rate);
  sink.write_text("stress_components", "xx, xy, xz, yx, yy, yz, zx, zy, zz (row-major)");
}

void RheologyObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  const StressParts& parts = *snapshot.stress;
  const Mat3 total = parts.total();
  // Stress in units of eta_f * gdot: eta_s = sigma_xy / (eta_f gdot) (physics.md).
  const double scale = snapshot.fluid_viscosity * snapshot.box.shear_rate;
  if (scale > 0.0) {
    statistics_.record(sink, "eta_s", total(0, 1) / scale);
    statistics_.record(sink, "eta_s_contact", parts.contact(0, 1) / scale);
    statistics_.record(sink, "eta_s_lubrication", parts.lubrication(0, 1) / scale);
    statistics_.record(sink, "eta_s_stresslet", parts.stresslet(0, 1) / scale);
    statistics_.record(sink, "eta_s_solvent", parts.solvent(0, 1) / scale);
    statistics_.record(sink, "eta_s_kinetic", parts.kinetic(0, 1) / scale);
  }
  statistics_.record(sink, "shear_stress", total(0, 1));
  statistics_.record(sink, "N1", total(0, 0) - total(1, 1));
  statistics_.record(sink, "N2", total(1, 1) - total(2, 2));
  // Particle pressure: minus a third of the trace of the particle (non-solvent) stress.
  const Mat3 particle = total - parts.solvent;
  statistics_.record(sink, "particle_pressure", -particle.trace() / 3.0);
  std::array<double, 9> row{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) row[static_cast<std::size_t>(3 * r + c)] = total(r, c);
  sink.append_row("stress_total", row);
}

void RheologyObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  statistics_.write(sink, summary, prefix);
}

}  // namespace thicket::observers
