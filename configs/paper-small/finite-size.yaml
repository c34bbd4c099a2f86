# Finite size near jamming (docs/reproduction.md, "Finite size"): the paper-small scene with
# 1872 spheres (configs/paper's N) at one point within about 0.01 of the 500-sphere phi_J of
# each friction, against the same points of sweep.yaml. Everything else (stiffness rule,
# averaging over strain 1-7, seed) as base.yaml, so N is the only difference.
#   thicket sweep configs/paper-small/finite-size.yaml --jobs 2     # ~30 min per point, one thread
base: base.yaml
output: results-finite-size
grid:
  - {particles.count: [1872], forces.contact.friction: [1.0e-4], volume_fraction: [0.635]}
  - {particles.count: [1872], forces.contact.friction: [0.5], volume_fraction: [0.575]}
  - {particles.count: [1872], forces.contact.friction: [10.0], volume_fraction: [0.545]}
