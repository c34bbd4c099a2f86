# configs/paper-small's 78 points (its base.yaml, off_target: stop) with the contacts on substeps
# (integrator.multiple_timestep: {inner: contact}) at the 18 near points (k_n >= 3.5e7 in the committed
# run) and the single step elsewhere: what the whole set costs with the lever where it pays.
# bench/sweeps/README.md.
base: ../../../configs/paper-small/base.yaml
output: results
grid:
  - {forces.contact.friction: [0.0001], volume_fraction: [0.52, 0.55, 0.58, 0.6, 0.62, 0.63]}
  - {forces.contact.friction: [0.0001], volume_fraction: [0.635, 0.64, 0.643], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [0.1], volume_fraction: [0.5, 0.54, 0.57, 0.59, 0.6, 0.61, 0.615]}
  - {forces.contact.friction: [0.1], volume_fraction: [0.62, 0.6175], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [0.2], volume_fraction: [0.5, 0.53, 0.56, 0.58, 0.59]}
  - {forces.contact.friction: [0.2], volume_fraction: [0.6, 0.605, 0.61], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.48, 0.51, 0.54, 0.56, 0.57]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.575, 0.58, 0.585], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [1.0], volume_fraction: [0.47, 0.5, 0.53, 0.55]}
  - {forces.contact.friction: [1.0], volume_fraction: [0.56, 0.565, 0.57, 0.575], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [10.0], volume_fraction: [0.46, 0.49, 0.52, 0.53, 0.54, 0.545]}
  - {forces.contact.friction: [10.0], volume_fraction: [0.55, 0.555], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.54], forces.contact.critical_load: [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.52, 0.56], forces.contact.critical_load: [3.0, 30.0, 300.0, 3000.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.54], forces.contact.critical_load: [60.0, 150.0, 200.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.52, 0.56], forces.contact.critical_load: [100.0, 150.0, 200.0]}
  - {forces.contact.friction: [0.0001], volume_fraction: [0.638], integrator.multiple_timestep.inner: ["contact"]}
  - {forces.contact.friction: [0.0001], volume_fraction: [0.49, 0.46]}
