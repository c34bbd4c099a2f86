# Finite size near jamming (docs/reproduction.md, "Finite size"): the paper-small scene with
# 1872 spheres (configs/paper's N) at one point within about 0.01 of the 500-sphere phi_J of
# each friction, against the same points of sweep.yaml. Everything else (stiffness rule,
# averaging over strain 1-7, seed) as base.yaml, so N is the only difference.
#   thicket sweep configs/paper-small/finite-size.yaml --jobs 2     # ~30 min per point, one thread
base: base.yaml
output: results-finite-size
grid:
  - {particles.count: [1872], forces.contact.friction: [1.0e-4], volume_fraction: [0.635]}
  - {particles.count: [1872], forces.contact.friction: [0.5], volume_fraction: [0.575]}
  - {particles.count: [1872], forces.contact.friction: [10.0], volume_fraction: [0.545]}
  # Appended (2026-12-17) after the frictional points had been rerun at St 0.0025 (low-stokes.yaml):
  # does N change how steeply eta_s rises near jamming at mu = 10 (Eq. 1 there asks for p = -4.2
  # at 500 spheres)? Two points of the mu = 10 series at 1872 spheres and low-stokes.yaml's Stokes
  # number and averaging (strain 1-4), against the same points of low-stokes.yaml.
  - {particles.count: [1872], particles.density: [0.0025], run.strain: [4.0], forces.contact.friction: [10.0],
     volume_fraction: [0.53, 0.55]}
