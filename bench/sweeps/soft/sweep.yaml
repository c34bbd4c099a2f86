# The soft set's 74 points (b3a7173's configs/paper-small/sweep.yaml): bench/sweeps/README.md.
base: base.yaml
output: results
grid:
  # Figs. 1-3 and 4a: volume fractions up to near phi_J(mu). The packer reaches phi = 0.65 at
  # most, so the frictionless series stops ~0.01 short of its phi_J.
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.52, 0.55, 0.58, 0.60, 0.62, 0.63, 0.64, 0.645, 0.65]}
  - {forces.contact.friction: [0.1], volume_fraction: [0.50, 0.54, 0.57, 0.59, 0.61, 0.615, 0.62, 0.625]}
  - {forces.contact.friction: [0.2], volume_fraction: [0.50, 0.53, 0.56, 0.58, 0.60, 0.605, 0.61, 0.615]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.48, 0.51, 0.54, 0.56, 0.575, 0.58, 0.585, 0.59]}
  - {forces.contact.friction: [1.0], volume_fraction: [0.47, 0.50, 0.53, 0.55, 0.565, 0.57, 0.575, 0.58]}
  # At mu = 10, phi >= 0.56 shear-jams 500 spheres (overlaps beyond 10%: docs/reproduction.md).
  - {forces.contact.friction: [10.0], volume_fraction: [0.46, 0.49, 0.52, 0.53, 0.54, 0.545, 0.55, 0.555]}
  # Figs. 4b,c: the critical load model at mu = 0.5, the onset stress sigma* = F_CLM/(1.5 pi d^2)
  # against the stress the flow sets (eta_s ~ 20-150 here at shear rate 1).
  - {forces.contact.friction: [0.5], volume_fraction: [0.54],
     forces.contact.critical_load: [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.52, 0.56],
     forces.contact.critical_load: [3.0, 30.0, 300.0, 3000.0]}
  # The frictional fraction changes between F_CLM = 30 and 300 (sigma/sigma* ~ 15 to 0.3).
  - {forces.contact.friction: [0.5], volume_fraction: [0.54], forces.contact.critical_load: [60.0, 150.0, 200.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.52, 0.56], forces.contact.critical_load: [100.0, 150.0, 200.0]}
