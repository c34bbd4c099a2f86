# The accuracy of multiple time steps (integrator.multiple_timestep, docs/speed-accuracy.md,
# "Multiple time steps"): the near-jamming and mid points of the reduced reproduction
# (configs/paper-small, the hard-sphere limit: stiffness auto at a mean overlap of 1e-4 d_s),
# run with the contacts on substeps and lubrication and drag once per step (touching_pairs:
# outer, the first variant measured). Compared with the same points of the committed single-step
# run (docs/reproduction/data/paper-small) by
#   /usr/bin/python3 bench/accuracy/multiple_timestep.py rule
# (resumable). The stiffness rule holds each run's k_n only to within 25% of its target, so the
# two runs differ in k_n as well: fixed.yaml compares at one k_n.
base: ../../../configs/paper-small/base.yaml
output: ../../../build/multiple-timestep-rule
set: {integrator.multiple_timestep.inner: contact, integrator.multiple_timestep.touching_pairs: outer}
grid:
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.62, 0.635]}
  - {forces.contact.friction: [0.1], volume_fraction: [0.615]}
