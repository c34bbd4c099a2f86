#include "thicket/observers/rheology_observer.hpp"

#include <gtest/gtest.h>

#include "thicket/framework/memory_sink.hpp"

namespace thicket::observers {
namespace {

TEST(RheologyObserver, SplitsTheViscosityIntoItsParts) {
  const auto schema = RheologyObserver::info().schema;
  const Settings settings = SettingsBuilder("test", ".").build(YAML::Load("{}"), *schema);
  RheologyObserver observer(settings);

  StressParts parts;
  parts.contact << -3.0, 2.0, 0.0, 2.0, -1.0, 0.0, 0.0, 0.0, -2.0;
  parts.lubrication(0, 1) = parts.lubrication(1, 0) = 0.5;
  parts.solvent(0, 1) = parts.solvent(1, 0) = 0.25;  // 2 eta_f E_xy = eta_f gdot
  SnapshotView view;
  view.fluid_viscosity = 0.5;
  view.box.shear_rate = 0.5;  // eta_f gdot = 0.25
  view.stress = &parts;
  MemorySink sink;
  observer.observe(view, sink);

  EXPECT_DOUBLE_EQ(sink.dataset("eta_s").values.at(0), (2.0 + 0.5 + 0.25) / 0.25);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_contact").values.at(0), 8.0);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_solvent").values.at(0), 1.0);
  EXPECT_DOUBLE_EQ(sink.dataset("N1").values.at(0), -3.0 - (-1.0));
  EXPECT_DOUBLE_EQ(sink.dataset("N2").values.at(0), -1.0 - (-2.0));
  EXPECT_DOUBLE_EQ(sink.dataset("particle_pressure").values.at(0), 2.0);  // -(-3 - 1 - 2)/3
  EXPECT_EQ(sink.dataset("stress_total").shape, (std::vector<std::size_t>{1, 9}));
}

}  // namespace
}  // namespace thicket::observers
