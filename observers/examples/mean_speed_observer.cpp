// An example observer plugin: the mean speed of the particles relative to the imposed flow,
//   s = scale * (1/N) sum_i |v_i - u_inf(x_i)|,   u_inf(x) = gdot y x_hat
// (docs/physics.md, "Imposed flow"): how fast the particles move off the affine shear, a
// measure of the non-affine (fluctuating) motion. One value per observation goes into the
// series `mean_speed` of the observer's group; its mean over the run goes into the summary.
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "thicket/framework/accumulators.hpp"
#include "thicket/framework/plugin.hpp"

namespace example {

class MeanSpeedObserver final : public thicket::Observer {
 public:
  explicit MeanSpeedObserver(double scale) : scale_(scale) {}

  // Only what is declared here is in the snapshot: asking it for anything else (say
  // snapshot.contacts()) throws thicket::UnrequestedSnapshotData, and the run fails saying so.
  [[nodiscard]] thicket::Needs needs() const override {
    return thicket::Need::positions | thicket::Need::velocities;
  }

  void observe(const thicket::SnapshotView& snapshot, thicket::Sink& sink) override {
    const std::size_t count = snapshot.particle_count();
    if (count == 0) {
      // Keep one entry per observation, aligned with the strain/step/time axes.
      sink.append("mean_speed", std::numeric_limits<double>::quiet_NaN());
      return;
    }
    // The model (thicket::ModelView) comes from the physics: the imposed shear rate, the fluid,
    // the contacts' friction law, the force terms.
    const double shear_rate = snapshot.model().shear_rate;
    const std::span<const thicket::Vec3> positions = snapshot.positions();    // one per particle
    const std::span<const thicket::Vec3> velocities = snapshot.velocities();
    double total = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
      const thicket::Vec3 affine_velocity(shear_rate * positions[i].y(), 0.0, 0.0);
      total += (velocities[i] - affine_velocity).norm();
    }
    const double mean_speed = scale_ * total / static_cast<double>(count);
    sink.append("mean_speed", mean_speed);
    speeds_.add(mean_speed);
  }

  void end_run(thicket::Sink& sink, thicket::Summary& summary, const std::string& summary_prefix) override {
    if (speeds_.count() == 0) {
      return;
    }
    // The blocked standard error accounts for successive snapshots being correlated.
    summary.set(summary_prefix + ".mean_speed",
                thicket::Summary::Mean{speeds_.mean(), speeds_.standard_error(), speeds_.count()});
    // The same attributes the built-in observers write beside their series.
    sink.set_attribute("mean_speed.mean", speeds_.mean());
    sink.set_attribute("mean_speed.stderr", speeds_.standard_error());
  }

  // Checkpoints (docs/writing-an-observer.md, "Checkpoints"): the speeds so far are all this
  // observer carries between observations, so a stopped run continues it exactly.
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(thicket::Sink& state) const override { speeds_.write_checkpoint(state, "speeds"); }
  void read_checkpoint(const thicket::StateReader& state) override { speeds_.read_checkpoint(state, "speeds"); }

 private:
  double scale_;
  thicket::BlockedMean speeds_;
};

// The parameters this observer accepts besides the common ones (type, name, every, at,
// after). Validation, defaults, `thicket list` and error messages all come from here.
std::shared_ptr<const thicket::ParameterSchema> mean_speed_schema() {
  auto schema = std::make_shared<thicket::ParameterSchema>(
      "mean_speed", "Mean particle speed relative to the affine shear flow.");
  schema->add(thicket::declare("scale", thicket::ParameterType::real,
                               "Factor the mean speed is multiplied by (e.g. 1 / (shear_rate * diameter)).")
                  .defaults_to("1.0")  // as YAML text
                  .greater_than(0.0));  // > 0, not >= 0
  return schema;
}

void register_components(thicket::Registry& registry) {
  registry.add_observer(
      {"mean_speed", "Mean particle speed relative to the affine flow u = shear_rate * y * x.",
       mean_speed_schema()},
      [](const thicket::Settings& params) {
        return std::make_unique<MeanSpeedObserver>(params.real("scale"));
      });
}

}  // namespace example

// Exports the entry points thicket looks for when it loads the plugin.
THICKET_PLUGIN(example::register_components)
