# The base scene of the full reproduction of the seed paper (docs/reproduction.md), at the
# paper's size, in the hard-sphere limit: a sheared suspension of 1872 bidisperse spheres
# (diameters 1 : 1.4, equal volumes), Hookean contacts with Coulomb friction, full regularised
# lubrication and Stokes drag, Lees-Edwards shear at rate 1, Stokes number rho gdot d^2 / eta_f = 0.04 (< 1, as the paper
# requires).
# The contact stiffness follows the stress (docs/physics.md, "Stiffness that follows the
# stress"): during the warm-up k_n is set so that the mean overlap is 1e-4 d_s, then held while
# the observers average. docs/speed-accuracy.md ("The hard-sphere limit") measures what that
# overlap leaves of each quantity's dependence on k_n; with the earlier fixed k_n = 1e6 (mean
# overlaps of 1-3e-3 d_s near jamming) eta_s 0.01 below phi_J was 6x low. k_n stays within
# [1e5, 3e8]: a state that needs more is jammed, or too expensive for this set (the rule says
# which in /final/stiffness). `balanced` sets the rest: the full lubrication model with
# gap_max = 0.1 and the step (5 x 0.1 tau_v or t_c/10, adapting); gap_min = 0.01 is the
# regularisation, a model choice.
# The sweep (sweep.yaml) sets friction, volume_fraction and the critical load per point.
accuracy: balanced
seed: 1
particles: {count: 1872, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact:
    friction: 0.5
    stiffness: auto
    # A point whose rule ends the warm-up at a bound with the overlap off its target is left out
    # of every fit: it stops there (status `stopped: why`) instead of averaging what no figure uses.
    auto_stiffness: {overlap: 1.0e-4, initial: 1.0e6, smallest: 1.0e5, largest: 3.0e8, off_target: stop}
    # The paper's contact is the Hookean spring alone; the lubrication acting in overlap is its
    # only dashpot (docs/physics.md, "restitution": a critical dashpot on every pair changed
    # nothing beyond the errors at mu = 1e-4, phi 0.63, k_n = 1e7).
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto}
# 2 strain units of warm-up (in which k_n settles), then 10 of averaging ("at least 10 strain
# units in steady state").
run: {strain: 12.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 2.0}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 2.0}}
  # Z without rattlers for frictional spheres, whose contacts are stable at 2 or more (with the
  # default threshold 4, d + 1, a frictional suspension at Z ~ 3-4 has no backbone left).
  - {type: coordination, name: coordination_frictional, rattler_threshold: 2, every: {strain: 0.02},
     after: {strain: 2.0}}
  # P(theta) of the total normal force (the paper's), a snapshot every 0.1 strain as in the
  # paper, normalised per snapshot and (run_normalised) by the mean over the run.
  - {type: force_distribution, every: {strain: 0.1}, after: {strain: 2.0}, bins: 60, theta_max: 6.0,
     run_normalised: true}
  # The same of the contact force alone (the paper's Fig. S6 check that lubrication does not
  # change P(theta)).
  - {type: force_distribution, name: force_distribution_contact, normal_force: contact, every: {strain: 0.1},
     after: {strain: 2.0}, bins: 60, theta_max: 6.0, run_normalised: true}
  # Over the pairs "at contact" as the regularised lubrication sees them: touching, or closer
  # than h_min (the paper's xi < xi_min); which pairs the paper's P(theta) counts it does not say.
  - {type: force_distribution, name: force_distribution_within_gap_min, pairs: within_gap_min,
     every: {strain: 0.1}, after: {strain: 2.0}, bins: 60, theta_max: 6.0, run_normalised: true}
  - {type: mobilization, every: {strain: 0.1}, after: {strain: 2.0}}
