// A complete plugin: registers one observer, `fixture_probe`.
#include <memory>

#include "thicket/framework/plugin.hpp"

namespace {

class ProbeObserver final : public thicket::Observer {
 public:
  [[nodiscard]] thicket::Needs needs() const override { return thicket::Need::positions; }
  void observe(const thicket::SnapshotView& snapshot, thicket::Sink& sink) override {
    // Its need, through the accessor (ABI 3): one position per particle.
    sink.append("particles", static_cast<double>(snapshot.positions().size()));
  }
};

void register_fixture(thicket::Registry& registry) {
  registry.add_observer(
      {"fixture_probe", "Counts particles (a test fixture).",
       std::make_shared<thicket::ParameterSchema>("fixture_probe", "Counts particles.")},
      [](const thicket::Settings&) { return std::make_unique<ProbeObserver>(); });
}

}  // namespace

THICKET_PLUGIN(register_fixture)
