#pragma once
#include <cstddef>
#include <vector>

#include "thicket/graphs/force_network.hpp"

namespace thicket::graphs {

// The most compressive principal stress of one grain (definitions: Peters, Muthuswamy, Wibowo &
// Tordesillas, Phys. Rev. E 72, 041307 (2005)). The particle stress is
// s_i = sum_c sym(l_ic (x) f_ic), without the 1/V_i factor; compression is negative.
struct PrincipalStress {
  double magnitude = 0.0;            // |sigma_1|, 0 when no eigenvalue is negative
  Vec3 direction = Vec3::Zero();     // unit major principal direction d_i (sign-free), 0 if none
};

// One entry per grain (vertex order).
[[nodiscard]] std::vector<PrincipalStress> major_principal_stresses(const ForceNetwork& network);

struct ForceChainParameters {
  double stress_factor = 1.0;   // highly stressed: |sigma_1| > stress_factor * mean |sigma_1|
  double angle_degrees = 45.0;  // a link's branch lies within this angle of d_i and d_j (Peters)
  std::size_t min_length = 3;   // chains of fewer grains are dropped
};

struct ForceChains {
  std::vector<std::vector<std::size_t>> chains;  // vertex indices, in order from one end to the other
  std::size_t grains_in_chains = 0;
  double mean_length = 0.0;                      // grains per chain, 0 without chains
  std::size_t longest = 0;
};

// Quasi-linear chains of highly stressed grains along their major principal directions, grown
// from seeds of decreasing |sigma_1|; each grain belongs to at most one chain. Throws
// std::invalid_argument for stress_factor < 0, an angle outside (0, 90] or min_length < 2.
[[nodiscard]] ForceChains find_force_chains(const ForceNetwork& network, const ForceChainParameters& parameters = {});

}  // namespace thicket::graphs
