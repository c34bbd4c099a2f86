# A dense frictional suspension with every built-in observer: 500 bidisperse spheres at
# phi = 0.55, Coulomb friction mu = 0.5, squeeze lubrication and Stokes drag, sheared to strain 3
# (about 30 s on one core). Lubrication is regularised at gap_min = 0.01 and the step fixed at
# half the viscous time tau_v = m_eff / (squeeze resistance at h_min) = 4.44e-5 (two small
# spheres at density 0.04), as in docs/validation.md; `timestep: auto` would take 0.1 tau_v.
seed: 2
particles: {count: 500, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact: {stiffness: 1.0e5, friction: 0.5}
  lubrication: {model: normal, gap_min: 1.0e-2, gap_max: 0.05}
  drag: {}
integrator: {timestep: 2.22e-5}
run: {strain: 3.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 1.0}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 1.0}}
  - {type: force_distribution, every: {strain: 0.1}, after: {strain: 1.0}}
  - {type: mobilization, every: {strain: 0.1}, after: {strain: 1.0}}
