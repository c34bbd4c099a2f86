#pragma once
#include <cstdint>

#include "thicket/framework/linear_algebra.hpp"

namespace thicket::physics {

// The stored tangential spring of one frictional contact (Silbert et al. 2001), keyed by the
// particle ids, not by array indices, so that it is found again whatever the particle order
// (a restart, a reordering) and whichever periodic image the pair is seen through.
// Canonical form: id_i < id_j, and `stretch` is s as seen from id_i, i.e. the spring's force
// on particle id_i is F_t = -k_t s (the force on id_j is -F_t, and its stretch -s).
// The stretch is a lab-frame vector: a Lees-Edwards boundary crossing changes only the image
// through which the pair is seen, not s.
struct TangentialSpring {
  std::uint64_t id_i = 0;
  std::uint64_t id_j = 0;
  Vec3 stretch = Vec3::Zero();
};

}  // namespace thicket::physics
