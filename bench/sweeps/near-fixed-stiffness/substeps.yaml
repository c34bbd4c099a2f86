# The same points with the contacts on substeps (integrator.multiple_timestep, touching_pairs: inner).
# Written by make_sweeps.py from docs/reproduction/data/paper-small; bench/sweeps/README.md.
base: base.yaml
output: results-substeps
grid:
- {forces.contact.friction: [0.0001], volume_fraction: [0.635], forces.contact.stiffness: [49788312.01948984], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.0001], volume_fraction: [0.64], forces.contact.stiffness: [300000000.0], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.0001], volume_fraction: [0.643], forces.contact.stiffness: [300000000.0], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.1], volume_fraction: [0.62], forces.contact.stiffness: [300000000.0], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.1], volume_fraction: [0.6175], forces.contact.stiffness: [86099948.91453916], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.2], volume_fraction: [0.6], forces.contact.stiffness: [35014735.573497385], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.2], volume_fraction: [0.605], forces.contact.stiffness: [74863179.0195936], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.2], volume_fraction: [0.61], forces.contact.stiffness: [300000000.0], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.5], volume_fraction: [0.575], forces.contact.stiffness: [46391450.79062181], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.5], volume_fraction: [0.58], forces.contact.stiffness: [44433561.72396079], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.5], volume_fraction: [0.585], forces.contact.stiffness: [100388305.60208485], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [1.0], volume_fraction: [0.56], forces.contact.stiffness: [42346920.35338232], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [1.0], volume_fraction: [0.565], forces.contact.stiffness: [42558347.598555855], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [1.0], volume_fraction: [0.57], forces.contact.stiffness: [93189214.16419081], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [1.0], volume_fraction: [0.575], forces.contact.stiffness: [238795301.74125215], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [10.0], volume_fraction: [0.55], forces.contact.stiffness: [43297111.171274535], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [10.0], volume_fraction: [0.555], forces.contact.stiffness: [67234051.8736155], integrator.multiple_timestep.inner: [contact]}
- {forces.contact.friction: [0.0001], volume_fraction: [0.638], forces.contact.stiffness: [106450342.60423301], integrator.multiple_timestep.inner: [contact]}
