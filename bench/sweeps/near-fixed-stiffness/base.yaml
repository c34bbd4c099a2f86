# configs/paper-small/base.yaml with k_n fixed (set per point by single-step.yaml and
# substeps.yaml) instead of the stiffness rule: the near points' numbers with the single step and
# with multiple time steps at the same k_n, so that the integrators' difference is measured apart
# from the scatter of the k_n a run's rule picks (bench/sweeps/README.md). Everything else is
# configs/paper-small/base.yaml's.
accuracy: balanced
seed: 1
particles: {count: 500, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact:
    friction: 0.5
    stiffness: 1.0e8  # set per point by the sweep files (the k_n the committed run's rule held)
    # The paper's contact is the Hookean spring alone; the lubrication acting in overlap is its
    # only dashpot (docs/physics.md, "restitution": a critical dashpot on every pair changed
    # nothing beyond the errors at mu = 1e-4, phi 0.63, k_n = 1e7).
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto}
# 1 strain unit of warm-up (in which k_n settles), then 6 of averaging (the paper: >= 10;
# docs/reproduction.md says what the shorter average costs in precision).
run: {strain: 7.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 1.0}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 1.0}}
  # Z without rattlers for frictional spheres, whose contacts are stable at 2 or more (with the
  # default threshold 4, d + 1, a frictional suspension at Z ~ 3-4 has no backbone left).
  - {type: coordination, name: coordination_frictional, rattler_threshold: 2, every: {strain: 0.02},
     after: {strain: 1.0}}
  # P(theta) of the total normal force (the paper's), a snapshot every 0.1 strain as in the
  # paper, normalised per snapshot and (run_normalised) by the mean over the run.
  - {type: force_distribution, every: {strain: 0.1}, after: {strain: 1.0}, bins: 60, theta_max: 6.0,
     run_normalised: true}
  # The same of the contact force alone (the paper's Fig. S6 check that lubrication does not
  # change P(theta)).
  - {type: force_distribution, name: force_distribution_contact, normal_force: contact, every: {strain: 0.1},
     after: {strain: 1.0}, bins: 60, theta_max: 6.0, run_normalised: true}
  # Over the pairs "at contact" as the regularised lubrication sees them: touching, or closer
  # than h_min (the paper's xi < xi_min); which pairs the paper's P(theta) counts it does not say.
  - {type: force_distribution, name: force_distribution_within_gap_min, pairs: within_gap_min,
     every: {strain: 0.1}, after: {strain: 1.0}, bins: 60, theta_max: 6.0, run_normalised: true}
  - {type: mobilization, every: {strain: 0.1}, after: {strain: 1.0}}
