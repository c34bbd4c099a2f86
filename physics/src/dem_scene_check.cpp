// Checks across the DEM's scene keys (each key alone is validated by its schema).
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/compression_packer.hpp"

namespace thicket::physics {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string vector_text(const Vec3& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

void check_count(const Settings& scene, const Settings& particles) {
  if (!scene.has("volume_fraction")) {
    scene.fail("volume_fraction", "a volume_fraction (0 < phi <= " +
                                      number(CompressionPacker::reachable_volume_fraction) +
                                      ") to size the cube for particles.count",
               "none");
  }
  const double phi = scene.real("volume_fraction");
  if (phi > CompressionPacker::reachable_volume_fraction) {
    scene.fail("volume_fraction",
               "volume_fraction <= " + number(CompressionPacker::reachable_volume_fraction) +
                   " (the growth packing jams near there; for denser states start from a sheared run's "
                   "final state with particles.from)",
               number(phi));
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
}

void check_explicit(const Settings& scene, const Settings& particles) {
  if (!scene.has("box")) {
    particles.fail("explicit", "a top-level box: {size: [Lx, Ly, Lz]} with particles.explicit", "no box");
  }
  const Vec3 size = scene.section("box").vector3("size");
  for (const Settings& item : particles.sections("explicit")) {
    const Vec3 x = item.vector3("position");
    if ((x.array() < 0.0).any() || (x.array() >= size.array()).any()) {
      item.fail("position", "a position inside the box [0, " + number(size.x()) + ") x [0, " + number(size.y()) +
                                ") x [0, " + number(size.z()) + ")",
                vector_text(x));
    }
  }
}

void check_no_box_keys(const Settings& scene, const std::string& source) {
  if (scene.has("box")) scene.fail("box", "no box with " + source + " (the box comes from it)", "a box");
  if (scene.has("volume_fraction")) {
    scene.fail("volume_fraction", "no volume_fraction with " + source + " (it fixes the box)", "a volume_fraction");
  }
}

}  // namespace

void check_dem_scene(const Settings& scene) {
  const Settings& particles = scene.section("particles");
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

  const Settings& flow = scene.section("flow");
  if (flow.has("stokes_number")) {
    if (particles.given("density")) {
      flow.fail("stokes_number", "either particles.density or flow.stokes_number, not both", "both");
    }
    if (!(flow.real("shear_rate") > 0.0)) {
      flow.fail("stokes_number", "a flow.shear_rate > 0 with a Stokes number (St = rho gdot d_s^2 / eta_f)",
                "shear_rate " + number(flow.real("shear_rate")));
    }
  }
}

}  // namespace thicket::physics
