# The accuracy of multiple time steps (integrator.multiple_timestep, docs/speed-accuracy.md,
# "Multiple time steps"): the near-jamming and mid points of the reduced reproduction
# (configs/paper-small, the hard-sphere limit: stiffness auto at a mean overlap of 1e-4 d_s),
# run with the contacts on substeps and lubrication and drag once per step. Compared with the
# same points of the committed single-step run (docs/reproduction/data/paper-small) by
#   /usr/bin/python3 bench/accuracy/multiple_timestep.py
# which runs this sweep first (resumable) unless --compare-only.
base: ../../../configs/paper-small/base.yaml
output: ../../../build/multiple-timestep-accuracy
set: {integrator.multiple_timestep.inner: contact}
grid:
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.62, 0.635, 0.64]}
  - {forces.contact.friction: [0.1], volume_fraction: [0.615]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.58]}
  - {forces.contact.friction: [1.0], volume_fraction: [0.57]}
  - {forces.contact.friction: [10.0], volume_fraction: [0.55]}
