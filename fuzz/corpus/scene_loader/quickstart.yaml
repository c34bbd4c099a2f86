# A small sheared suspension that runs in seconds: 500 bidisperse spheres (d = 1 and 1.4,
# equal volumes) at volume fraction 0.3, Hookean contacts and Stokes drag, sheared to strain 2.
seed: 1
particles:
  count: 500
  diameters: [1.0, 1.4]
volume_fraction: 0.3
fluid: {viscosity: 1.0}
flow: {shear_rate: 1.0, stokes_number: 0.1}
forces:
  contact: {stiffness: 1.0e4}
  drag: {}
integrator: {timestep: auto}
run: {strain: 2.0}
observers:
  - {type: rheology, every: {strain: 0.05}, after: {strain: 0.5}}
  - {type: coordination, every: {strain: 0.05}, after: {strain: 0.5}}
