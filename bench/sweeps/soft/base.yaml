# The soft set of 2026-12-13 (b3a7173's configs/paper-small, docs/reproduction.md "The soft run"),
# the baseline of issue 17's item 1: k_n fixed at 1e6, which `accuracy: balanced` set then and no
# longer does, so it is written out here; everything else as it was. bench/sweeps/README.md.
# The base scene of the reduced reproduction of the seed paper (docs/reproduction.md): a sheared
# suspension of 500 bidisperse spheres (diameters 1 : 1.4, equal volumes), Hookean contacts with
# Coulomb friction, full regularised lubrication and Stokes drag, Lees-Edwards shear at rate 1.
# Stokes number rho gdot d^2 / eta_f = 0.04 (< 1, as the paper requires). The `balanced` preset
# (docs/speed-accuracy.md) set k_n = 1e6 then (written out below), the full lubrication model with
# gap_max = 0.1 and the step (5 x 0.1 tau_v, adapting); gap_min = 0.01 is the regularisation.
# The sweep (sweep.yaml) sets friction, volume_fraction and the critical load per point.
accuracy: balanced
seed: 1
particles: {count: 500, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact: {friction: 0.5, stiffness: 1.0e6}
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto}
# 1 strain unit of warm-up, then 6 of averaging (the paper: >= 10; docs/reproduction.md says
# what the shorter average costs in precision).
run: {strain: 7.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 1.0}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 1.0}}
  # P(theta) of the total normal force (the paper's), a snapshot every 0.1 strain as in the paper.
  - {type: force_distribution, every: {strain: 0.1}, after: {strain: 1.0}, bins: 60, theta_max: 6.0}
  # The same of the contact force alone (the paper's Fig. S6 check that lubrication does not
  # change P(theta)).
  - {type: force_distribution, name: force_distribution_contact, normal_force: contact, every: {strain: 0.1},
     after: {strain: 1.0}, bins: 60, theta_max: 6.0}
  - {type: mobilization, every: {strain: 0.1}, after: {strain: 1.0}}
