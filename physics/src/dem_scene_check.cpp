// Checks across the DEM's scene keys (each key alone is validated by its schema).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/builtin_force_terms.hpp"
#include "thicket/physics/compression_packer.hpp"
#include "thicket/physics/species_mix.hpp"

namespace thicket::physics {
namespace {

std::string vector_text(const Vec3& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

std::string list_text(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) text += (k ? ", " : "") + number_text(values[k]);
  return text + "]";
}

// A mix the packing can make: every sphere's volume a normal double, at least one sphere of
// every species after rounding (a bidisperse scene with no large spheres is another scene than
// the one written), and a cube of finite size.
void check_species_mix(const Settings& scene, const Settings& particles) {
  const std::vector<double> diameters = particles.reals("diameters");
  for (const double d : diameters) {
    const double volume = d * d * d;
    if (!std::isnormal(volume) || !std::isfinite(volume)) {
      particles.fail("diameters",
                     "diameters whose cube d^3 is a finite, nonzero number (" +
                         number_text(std::cbrt(std::numeric_limits<double>::min())) + " <= d <= " +
                         number_text(std::cbrt(std::numeric_limits<double>::max())) + ")",
                     number_text(d) + " in " + list_text(diameters));
    }
  }
  const bool ratio_given = particles.has("volume_ratio");
  const std::vector<double> ratios = ratio_given ? particles.reals("volume_ratio") : std::vector<double>{};
  const auto total = static_cast<std::size_t>(particles.integer("count"));
  const std::vector<double> fractions = species_number_fractions(diameters, ratios);
  const std::vector<std::size_t> counts = species_counts(total, diameters, ratios);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] > 0) continue;
    const std::string mix = ratio_given ? "volume_ratio " + list_text(ratios) : "equal volumes (no volume_ratio)";
    const double enough = std::ceil(1.0 / fractions[k]);  // a count at which it gets a whole sphere
    const std::string count_remedy =
        enough <= max_particle_count ? "raise count to at least " + number_text(enough) + ", " : "";
    const std::string expected =
        "at least one sphere of each diameter: with count " + std::to_string(total) + " and " + mix + " d = " +
        number_text(diameters[k]) + " gets " + number_text(static_cast<double>(total) * fractions[k]) + " spheres; " +
        count_remedy + "give d = " + number_text(diameters[k]) +
        " a larger share of volume_ratio, or drop it from diameters";
    const std::string got = " (0 spheres of d = " + number_text(diameters[k]) + ")";
    if (ratio_given) particles.fail("volume_ratio", expected, list_text(ratios) + got);
    particles.fail("count", expected, std::to_string(total) + got);
  }
  const double side = cubic_box_side(counts, diameters, scene.real("volume_fraction"));
  if (!std::isfinite(side) || !(side > 0.0)) {
    particles.fail("count", "spheres whose total volume is a finite number (smaller diameters or fewer spheres)",
                   std::to_string(total) + " of " + list_text(diameters));
  }
}

void check_count(const Settings& scene, const Settings& particles) {
  if (!scene.has("volume_fraction")) {
    scene.fail("volume_fraction", "a volume_fraction (0 < phi <= " +
                                      number_text(CompressionPacker::reachable_volume_fraction) +
                                      ") to size the cube for particles.count",
               "none");
  }
  const double phi = scene.real("volume_fraction");
  if (phi > CompressionPacker::reachable_volume_fraction && !scene.has("compression")) {
    scene.fail("volume_fraction",
               "volume_fraction <= " + number_text(CompressionPacker::reachable_volume_fraction) +
                   " (the growth packing jams near there; for denser states compress under shear with "
                   "compression: {start, rate}, or start from a sheared run's final state with particles.from)",
               number_text(phi));
  }
  if (scene.has("box")) {
    scene.fail("box", "no box with particles.count (the cube follows from volume_fraction)", "a box");
  }
  const std::vector<double> diameters = particles.reals("diameters");
  std::vector<double> sorted = diameters;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    particles.fail("diameters", "distinct diameters (one per species)", "a repeated diameter");
  }
  if (particles.has("volume_ratio") && particles.reals("volume_ratio").size() != diameters.size()) {
    particles.fail("volume_ratio", "one volume ratio per diameter (" + std::to_string(diameters.size()) + ")",
                   std::to_string(particles.reals("volume_ratio").size()) + " values");
  }
  check_species_mix(scene, particles);
}

void check_explicit(const Settings& scene, const Settings& particles) {
  if (!scene.has("box")) {
    particles.fail("explicit", "a top-level box: {size: [Lx, Ly, Lz]} with particles.explicit", "no box");
  }
  const Vec3 size = scene.section("box").vector3("size");
  for (const Settings& item : particles.sections("explicit")) {
    const Vec3 x = item.vector3("position");
    if ((x.array() < 0.0).any() || (x.array() >= size.array()).any()) {
      item.fail("position",
                "a position inside the box [0, " + number_text(size.x()) + ") x [0, " + number_text(size.y()) +
                    ") x [0, " + number_text(size.z()) + ")",
                vector_text(x));
    }
  }
}

void check_no_box_keys(const Settings& scene, const std::string& source) {
  if (scene.has("box")) scene.fail("box", "no box with " + source + " (the box comes from it)", "a box");
  // With a compression, volume_fraction is the target the state is compressed to.
  if (scene.has("volume_fraction") && !scene.has("compression")) {
    scene.fail("volume_fraction", "no volume_fraction with " + source + " (it fixes the box)", "a volume_fraction");
  }
}

double warm_up_of(const Settings& observer) {
  return observer.has("after") ? observer.section("after").real("strain") : 0.0;
}

void check_compression(const Settings& scene, const Settings& particles) {
  if (!scene.has("compression")) return;
  const Settings& compression = scene.section("compression");
  if (particles.has("explicit")) {
    scene.fail("compression", "particles.count or particles.from with a compression", "particles.explicit");
  }
  if (!scene.has("volume_fraction")) {
    scene.fail("volume_fraction", "the volume fraction the compression ends at", "none");
  }
  const double phi = scene.real("volume_fraction");
  if (!particles.has("count")) {
    if (compression.has("start")) {
      compression.fail("start", "no start with particles.from (the compression starts from that state's volume "
                                "fraction)",
                       number_text(compression.real("start")));
    }
    return;
  }
  if (!compression.has("start")) {
    compression.fail("start", "the volume fraction packed at strain 0 (with particles.count)", "none");
  }
  const double start = compression.real("start");
  if (!(start < phi)) {
    compression.fail("start", "a start below volume_fraction " + number_text(phi), number_text(start));
  }
  const double end = (phi - start) / compression.real("rate");
  const Settings& run = scene.section("run");
  if (run.has("strain") && run.real("strain") < end) {
    run.fail("strain", "a run at least as long as the compression (to strain " + number_text(end) + ")",
             number_text(run.real("strain")));
  }
  check_observers_start_after(scene, end, "the compression to volume_fraction " + number_text(phi) + " ends there");
}

void check_contact_stiffness(const Settings& scene) {
  if (!scene.section("forces").has("contact")) return;
  const Settings& contact = scene.section("forces").section("contact");
  if (contact.has("restitution") && contact.real("damping") > 0.0) {
    contact.fail("restitution", "either damping (a coefficient) or restitution, not both",
                 "damping " + number_text(contact.real("damping")));
  }
  if (contact.has("damping_per_mass") && contact.real("damping") > 0.0) {
    contact.fail("damping_per_mass", "either damping (a coefficient) or damping_per_mass, not both",
                 "damping " + number_text(contact.real("damping")));
  }
  if (contact.has("damping_per_mass") && contact.has("restitution")) {
    contact.fail("damping_per_mass", "either restitution or damping_per_mass, not both",
                 "restitution " + number_text(contact.real("restitution")));
  }
  const bool automatic = contact.is_auto("stiffness");
  if (!automatic) {
    if (contact.has("auto_stiffness")) {
      contact.fail("auto_stiffness", "no auto_stiffness with a given stiffness (it is the rule of stiffness: auto)",
                   "stiffness " + number_text(contact.real("stiffness")));
    }
    return;
  }
  if (!contact.has("auto_stiffness")) {
    contact.fail("stiffness", "with stiffness: auto, its rule forces.contact.auto_stiffness: {overlap: TARGET} "
                              "(TARGET of d_s, e.g. 1.0e-3)",
                 "auto without auto_stiffness");
  }
  const Settings& rule = contact.section("auto_stiffness");
  const double smallest = rule.real("smallest");
  const double largest = rule.real("largest");
  if (!(smallest <= largest)) {
    rule.fail("smallest", "smallest <= largest (" + number_text(largest) + ")", number_text(smallest));
  }
  const double initial = rule.real("initial");
  if (initial < smallest || initial > largest) {
    rule.fail("initial", "an initial k_n within [smallest, largest] = [" + number_text(smallest) + ", " +
                             number_text(largest) + "]",
              number_text(initial));
  }
  const Settings& integrator = scene.section("integrator");
  if (!integrator.is_auto("timestep")) {
    integrator.fail("timestep", "timestep: auto with forces.contact.stiffness: auto (the step follows k_n)",
                    number_text(integrator.real("timestep")));
  }
  const double until = stiffness_settle_strain(scene);
  if (rule.has("until")) {
    check_observers_start_after(scene, until, "forces.contact.auto_stiffness changes k_n until then");
  }
}

// Without flow no strain accumulates: a run length or a trigger in strain would never be reached.
void check_strain_needs_flow(const Settings& scene) {
  const Settings& flow = scene.section("flow");
  const double shear_rate = flow.has("shear_rate") ? flow.real("shear_rate") : 0.0;
  const Settings& run = scene.section("run");
  if (shear_rate <= 0.0 && run.has("strain")) {
    run.fail("strain", "run.steps when flow.shear_rate is 0 (no strain accumulates)", "run.strain");
  }
  if (shear_rate > 0.0) return;
  for (const Settings& entry : scene.sections("observers")) {
    if (entry.has("every") && entry.section("every").has("strain")) {
      entry.section("every").fail("strain", "every: {steps: n} when flow.shear_rate is 0", "a strain interval");
    }
    if (entry.has("at")) entry.fail("at", "every: {steps: n} when flow.shear_rate is 0", "at: strains");
    if (entry.has("after") && entry.section("after").real("strain") > 0.0) {
      entry.section("after").fail("strain", "no warm-up strain when flow.shear_rate is 0", "a strain");
    }
  }
}

}  // namespace

std::optional<double> earliest_observer_warm_up(const Settings& scene) {
  std::optional<double> earliest;
  for (const Settings& observer : scene.sections("observers")) {
    earliest = std::min(earliest.value_or(warm_up_of(observer)), warm_up_of(observer));
  }
  return earliest;
}

void check_observers_start_after(const Settings& scene, double strain, const std::string& why) {
  const std::vector<Settings>& observers = scene.sections("observers");
  for (const Settings& observer : observers) {
    const double warm_up = warm_up_of(observer);
    // The same round-off slack as the triggers (1e-9 relative).
    if (warm_up >= strain * (1.0 - 1e-9)) continue;
    const std::string expected = "a warm-up after: {strain: >= " + number_text(strain) + "} (" + why +
                                 "; no observer may average while the model changes)";
    if (observer.has("after")) observer.section("after").fail("strain", expected, number_text(warm_up));
    observer.fail("type", expected, "no warm-up");
  }
}

double stiffness_settle_strain(const Settings& scene) {
  return auto_stiffness_until(scene.section("forces").section("contact").section("auto_stiffness"),
                              earliest_observer_warm_up(scene));
}

void check_dem_scene(const Settings& scene) {
  const Settings& particles = scene.section("particles");
  check_compression(scene, particles);
  if (particles.has("count")) {
    check_count(scene, particles);
  } else {
    const std::string source = particles.has("explicit") ? "particles.explicit" : "particles.from";
    for (const char* key : {"diameters", "volume_ratio"}) {
      if (particles.given(key)) particles.fail(key, std::string("no ") + key + " with " + source, "a value");
    }
    if (particles.has("explicit")) {
      if (scene.has("volume_fraction")) {
        scene.fail("volume_fraction", "no volume_fraction with particles.explicit (the box is given)",
                   "a volume_fraction");
      }
      check_explicit(scene, particles);
    } else {
      check_no_box_keys(scene, source);
    }
  }

  check_contact_stiffness(scene);

  const Settings& flow = scene.section("flow");
  if (flow.has("stokes_number")) {
    if (particles.given("density")) {
      flow.fail("stokes_number", "either particles.density or flow.stokes_number, not both", "both");
    }
    if (!(flow.real("shear_rate") > 0.0)) {
      flow.fail("stokes_number", "a flow.shear_rate > 0 with a Stokes number (St = rho gdot d_s^2 / eta_f)",
                "shear_rate " + number_text(flow.real("shear_rate")));
    }
  }
  check_strain_needs_flow(scene);
}

}  // namespace thicket::physics
