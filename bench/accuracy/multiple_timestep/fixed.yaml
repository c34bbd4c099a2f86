# Multiple time steps against the single step at a fixed k_n, the one the stiffness rule held at
# each point in the committed single-step run (docs/reproduction/data/paper-small, points 4, 6
# and 32): run by bench/accuracy/multiple_timestep.py --fixed (resumable).
base: fixed-stiffness.yaml
output: ../../../build/multiple-timestep-fixed
grid:
  # The single step.
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.62], forces.contact.stiffness: [9.0e6]}
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.635], forces.contact.stiffness: [5.0e7]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.58], forces.contact.stiffness: [4.4e7]}
  # The contacts on substeps, with the touching pairs' lubrication on them (the default) or not.
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.62], forces.contact.stiffness: [9.0e6],
     integrator.multiple_timestep.touching_pairs: [inner, outer]}
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.635], forces.contact.stiffness: [5.0e7],
     integrator.multiple_timestep.touching_pairs: [inner, outer]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.58], forces.contact.stiffness: [4.4e7],
     integrator.multiple_timestep.touching_pairs: [inner, outer]}
  # Appended: a second seed at mu = 0.5, where the default's <theta^2> was 3.1 sigma low with seed 1.
  - {seed: [2], forces.contact.friction: [0.5], volume_fraction: [0.58], forces.contact.stiffness: [4.4e7]}
  - {seed: [2], forces.contact.friction: [0.5], volume_fraction: [0.58], forces.contact.stiffness: [4.4e7],
     integrator.multiple_timestep.touching_pairs: [inner]}
