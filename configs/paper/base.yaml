# The base scene of the full reproduction of the seed paper (docs/reproduction.md), at the
# paper's size: 1872 bidisperse spheres (diameters 1 : 1.4, equal volumes) sheared at rate 1,
# Hookean contacts (k_t = 2/7 k_n) with Coulomb friction, full regularised lubrication and
# Stokes drag, Stokes number rho gdot d^2 / eta_f = 0.04 (< 1, as the paper requires).
# The `balanced` preset (docs/speed-accuracy.md: within the paper's error bars against the
# reference settings) sets k_n = 1e6 (k_n >> sigma d, the paper's hard-sphere check; the
# largest overlap is in each point's summary), the full lubrication model with gap_max = 0.1,
# and the adapting step; gap_min = 0.01 is the regularisation, a model choice.
# The sweep (sweep.yaml) sets friction, volume_fraction and the critical load per point.
accuracy: balanced
seed: 1
particles: {count: 1872, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact: {friction: 0.5}
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto}
# 2 strain units of warm-up, then 10 of averaging ("at least 10 strain units in steady state").
run: {strain: 12.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 2.0}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 2.0}}
  # P(theta) of the total normal force, a snapshot every 0.1 strain (the paper's).
  - {type: force_distribution, every: {strain: 0.1}, after: {strain: 2.0}, bins: 60, theta_max: 6.0}
  # The same of the contact force alone (the paper's Fig. S6 check that lubrication does not
  # change P(theta)).
  - {type: force_distribution, name: force_distribution_contact, normal_force: contact, every: {strain: 0.1},
     after: {strain: 2.0}, bins: 60, theta_max: 6.0}
  - {type: mobilization, every: {strain: 0.1}, after: {strain: 2.0}}
