#include "thicket/observers/rheology_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "thicket/framework/memory_sink.hpp"

namespace thicket::observers {
namespace {

RheologyObserver make_observer() {
  const auto schema = RheologyObserver::info().schema;
  const Settings settings = SettingsBuilder("test", ".").build(YAML::Load("{}"), *schema);
  return RheologyObserver(settings);
}

// A view holding what the observer asks for: the stress and the contacts (none), in a model of
// this shear rate and fluid viscosity.
SnapshotView stress_view(const StressParts& parts, const ModelView& model) {
  SnapshotView view;
  view.set_model(model);
  view.set_stress(parts);
  view.set_contacts({});
  return view;
}

ModelView model_of(double shear_rate, double fluid_viscosity = 1.0) {
  ModelView model;
  model.shear_rate = shear_rate;
  model.fluid_viscosity = fluid_viscosity;
  return model;
}

const Summary::Mean& mean_of(const Summary& summary, const std::string& key) {
  return std::get<Summary::Mean>(summary.entries().at(key));
}

TEST(RheologyObserver, SplitsTheViscosityIntoItsParts) {
  RheologyObserver observer = make_observer();
  StressParts parts;
  parts.contact << -3.0, 2.0, 0.0, 2.0, -1.0, 0.0, 0.0, 0.0, -2.0;
  parts.lubrication(0, 1) = parts.lubrication(1, 0) = 0.5;
  parts.solvent(0, 1) = parts.solvent(1, 0) = 0.25;  // 2 eta_f E_xy = eta_f gdot
  parts.kinetic(0, 1) = parts.kinetic(1, 0) = -0.125;
  const ModelView model = model_of(0.5, 0.5);  // eta_f gdot = 0.25
  const SnapshotView view = stress_view(parts, model);
  MemorySink sink;
  observer.observe(view, sink);

  EXPECT_DOUBLE_EQ(sink.dataset("eta_s").values.at(0), (2.0 + 0.5 + 0.25 - 0.125) / 0.25);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_contact").values.at(0), 8.0);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_lubrication").values.at(0), 2.0);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_stresslet").values.at(0), 0.0);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_solvent").values.at(0), 1.0);
  EXPECT_DOUBLE_EQ(sink.dataset("eta_s_kinetic").values.at(0), -0.5);
  EXPECT_DOUBLE_EQ(sink.dataset("shear_stress").values.at(0), 2.625);
  EXPECT_DOUBLE_EQ(sink.dataset("N1").values.at(0), -3.0 - (-1.0));
  EXPECT_DOUBLE_EQ(sink.dataset("N2").values.at(0), -1.0 - (-2.0));
  EXPECT_DOUBLE_EQ(sink.dataset("particle_pressure").values.at(0), 2.0);  // -(-3 - 1 - 2)/3
}

TEST(RheologyObserver, WritesTheSixComponentsOfEveryPartInTheDocumentedOrder) {
  RheologyObserver observer = make_observer();
  StressParts parts;
  // Distinct entries in every slot, so a swapped column would show; symmetric as the physics makes them.
  parts.contact << 1.0, 4.0, 5.0, 4.0, 2.0, 6.0, 5.0, 6.0, 3.0;
  parts.lubrication = 10.0 * parts.contact;
  parts.stresslet(0, 1) = parts.stresslet(1, 0) = 0.5;
  parts.solvent(0, 1) = parts.solvent(1, 0) = 0.25;
  parts.kinetic << -7.0, 0.0, 0.0, 0.0, -8.0, 0.0, 0.0, 0.0, -9.0;
  const ModelView model = model_of(0.0);
  const SnapshotView view = stress_view(parts, model);
  MemorySink sink;
  observer.begin_run(RunInfo{}, sink);
  observer.observe(view, sink);

  EXPECT_EQ(sink.text("stress_components").substr(0, 22), "xx, yy, zz, xy, xz, yz");
  const auto row = [&](const std::string& name) {
    const auto& data = sink.dataset(name);
    EXPECT_EQ(data.shape, (std::vector<std::size_t>{1, 6})) << name;
    return data.values;
  };
  EXPECT_EQ(row("stress_contact"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(row("stress_lubrication"), (std::vector<double>{10, 20, 30, 40, 50, 60}));
  EXPECT_EQ(row("stress_stresslet"), (std::vector<double>{0, 0, 0, 0.5, 0, 0}));
  EXPECT_EQ(row("stress_solvent"), (std::vector<double>{0, 0, 0, 0.25, 0, 0}));
  EXPECT_EQ(row("stress_kinetic"), (std::vector<double>{-7, -8, -9, 0, 0, 0}));
  EXPECT_EQ(row("stress_total"), (std::vector<double>{1 + 10 - 7, 2 + 20 - 8, 3 + 30 - 9, 4 + 40 + 0.75, 55, 66}));
}

TEST(RheologyObserver, ParticlePressureLeavesTheSolventOut) {
  RheologyObserver observer = make_observer();
  StressParts parts;
  parts.contact = -Mat3::Identity();        // p = 1
  parts.kinetic = -0.5 * Mat3::Identity();  // p = 0.5
  parts.solvent = -4.0 * Mat3::Identity();  // not a particle stress (traceless in the model, but not here)
  const ModelView model = model_of(0.0);
  const SnapshotView view = stress_view(parts, model);
  MemorySink sink;
  observer.observe(view, sink);
  EXPECT_DOUBLE_EQ(sink.dataset("particle_pressure").values.at(0), 1.5);
}

TEST(RheologyObserver, WithoutFlowThereIsNoViscosity) {
  RheologyObserver observer = make_observer();
  StressParts parts;
  parts.contact(0, 1) = parts.contact(1, 0) = 1.0;
  const ModelView model = model_of(0.0);
  const SnapshotView view = stress_view(parts, model);
  MemorySink sink;
  observer.observe(view, sink);
  Summary summary;
  observer.end_run(sink, summary, "rheology");
  for (const std::string name : {"eta_s", "eta_s_contact", "eta_s_lubrication", "eta_s_stresslet", "eta_s_solvent",
                                 "eta_s_kinetic"}) {
    EXPECT_FALSE(sink.has_dataset(name)) << name;
    EXPECT_EQ(summary.entries().count("rheology." + name), 0u) << name;
  }
  EXPECT_DOUBLE_EQ(sink.dataset("shear_stress").values.at(0), 1.0);
  EXPECT_TRUE(sink.has_dataset("stress_total"));
}

TEST(RheologyObserver, OverlapsAreInUnitsOfTheSmallDiameter) {
  // A chain of three touching spheres 0-1-2 of diameters 1.4, 2, 1.4: d_s = 1.4 (the smallest
  // in the snapshot, not a fixed 1), overlaps 0.014 and 0.042.
  const std::vector<double> radii{0.7, 1.0, 0.7};
  std::vector<ContactRecord> chain{{.i = 0, .j = 1, .overlap = 0.014}, {.i = 1, .j = 2, .overlap = 0.042}};
  const OverlapFigures figures = overlap_figures(chain, radii);
  EXPECT_DOUBLE_EQ(figures.max, 0.03);
  EXPECT_DOUBLE_EQ(figures.mean, 0.02);
  const OverlapFigures none = overlap_figures({}, radii);
  EXPECT_EQ(none.max, 0.0);
  EXPECT_TRUE(std::isnan(none.mean));

  RheologyObserver observer = make_observer();
  StressParts parts;
  const ModelView model = model_of(1.0);
  SnapshotView view = stress_view(parts, model);
  const std::vector<std::uint64_t> ids{0, 1, 2};
  const std::vector<std::uint8_t> species{0, 1, 0};
  view.set_particles(ids, radii, species);
  view.set_contacts(chain);
  MemorySink sink;
  observer.observe(view, sink);
  EXPECT_DOUBLE_EQ(sink.dataset("max_overlap").values.at(0), 0.03);
  EXPECT_DOUBLE_EQ(sink.dataset("mean_overlap").values.at(0), 0.02);

  // A snapshot without contacts: nothing overlaps (max 0); the mean is undefined, written as
  // NaN so the series stays aligned with the strain axis, and left out of the steady mean.
  view.set_contacts({});
  observer.observe(view, sink);
  EXPECT_EQ(sink.dataset("max_overlap").values.at(1), 0.0);
  EXPECT_TRUE(std::isnan(sink.dataset("mean_overlap").values.at(1)));
  Summary summary;
  observer.end_run(sink, summary, "rheology");
  EXPECT_DOUBLE_EQ(mean_of(summary, "rheology.max_overlap").mean, 0.015);
  EXPECT_DOUBLE_EQ(mean_of(summary, "rheology.mean_overlap").mean, 0.02);
  EXPECT_EQ(mean_of(summary, "rheology.mean_overlap").samples, 1);
}

TEST(RheologyObserver, SummaryHasTheMeanAndBlockedErrorOfEverySeriesAndComponent) {
  RheologyObserver observer = make_observer();
  MemorySink sink;
  // Two snapshots, sigma^C_xy = 1 then 3 (eta_f gdot = 1): mean 2; with two samples the
  // blocked error is the plain standard error of the mean, sqrt(((1-2)^2 + (3-2)^2)/(2 * 1)) = 1.
  for (double xy : {1.0, 3.0}) {
    StressParts parts;
    parts.contact(0, 1) = parts.contact(1, 0) = xy;
    parts.contact(2, 2) = -xy;
    const ModelView model = model_of(1.0);
    const SnapshotView view = stress_view(parts, model);
    observer.observe(view, sink);
  }
  Summary summary;
  observer.end_run(sink, summary, "rheology");
  for (const std::string key : {"rheology.eta_s", "rheology.eta_s_contact", "rheology.stress_contact.xy",
                                "rheology.stress_total.xy", "rheology.shear_stress"}) {
    const Summary::Mean& m = mean_of(summary, key);
    EXPECT_DOUBLE_EQ(m.mean, 2.0) << key;
    EXPECT_DOUBLE_EQ(m.stderr_, 1.0) << key;
    EXPECT_EQ(m.samples, 2) << key;
  }
  EXPECT_DOUBLE_EQ(mean_of(summary, "rheology.stress_contact.zz").mean, -2.0);
  EXPECT_DOUBLE_EQ(mean_of(summary, "rheology.N2").mean, 2.0);
  EXPECT_DOUBLE_EQ(mean_of(summary, "rheology.eta_s_lubrication").mean, 0.0);
  EXPECT_DOUBLE_EQ(mean_of(summary, "rheology.max_overlap").mean, 0.0);
  EXPECT_EQ(summary.entries().count("rheology.mean_overlap"), 0u);  // no contacts, no mean overlap
  EXPECT_TRUE(summary.entries().count("rheology.particle_pressure"));
  // Every part has its six components in the summary and a mean row in the sink.
  for (const std::string part : {"contact", "lubrication", "stresslet", "solvent", "kinetic", "total"}) {
    for (std::string_view component : symmetric_component_names) {
      EXPECT_EQ(summary.entries().count("rheology.stress_" + part + "." + std::string(component)), 1u)
          << part << " " << component;
    }
    EXPECT_EQ(sink.dataset("stress_" + part + "_mean").shape, (std::vector<std::size_t>{6}));
  }
  EXPECT_EQ(sink.dataset("stress_contact_mean").values, (std::vector<double>{0, 0, -2, 2, 0, 0}));
  EXPECT_DOUBLE_EQ(std::get<double>(sink.attribute("eta_s.mean")), 2.0);
}

}  // namespace
}  // namespace thicket::observers
