# Inertia near jamming with friction (docs/reproduction.md, "phi_J with friction"): the
# frictional near-jamming points of sweep.yaml at a 16x lower Stokes number (particles.density
# 0.0025 against 0.04). base.yaml's stiffness rule holds k_n at 2e7-1e8 there, where at St 0.04
# a contact, damped only by the lubrication's fixed dashpot in overlap, rebounds with e up to
# 0.6; at St 0.0025 its damping ratio is 4x higher (docs/speed-accuracy.md, "Inertia"). A
# critical dashpot on the normal alone (restitution 0) does not do the same at mu = 10 (same
# document). Averaged over strain 1-4 (3 units, half of sweep.yaml's 6), since each point takes
# about 4x the steps.
#   thicket sweep configs/paper-small/low-stokes.yaml --jobs 2     # ~10 min per point, one thread
base: base.yaml
output: results-low-stokes
grid:
  - {particles.density: [0.0025], run.strain: [4.0], forces.contact.friction: [10.0],
     volume_fraction: [0.53, 0.54, 0.545, 0.55, 0.555]}
  - {particles.density: [0.0025], run.strain: [4.0], forces.contact.friction: [0.5],
     volume_fraction: [0.56, 0.57, 0.575, 0.58, 0.585]}
  # Appended after the near points had answered (eta_s at mu = 10 up to 1.5x St 0.04's near
  # jamming): the mid and far mu = 10 points too, since at phi 0.50 and k_n 1e6 St 0.04 gave eta_s 12% above
  # St 0.0025 even with overdamped contacts (docs/speed-accuracy.md, "Inertia"), so that the
  # whole mu = 10 series is at one Stokes number.
  - {particles.density: [0.0025], run.strain: [4.0], forces.contact.friction: [10.0],
     volume_fraction: [0.46, 0.49, 0.52]}
  # Appended (2026-12-17): the mu = 1 series too, near points first, so that every series with
  # its Z_J from Eq. 2 (mu = 1 and 10, Fig. 3's high-friction exponents) is at one Stokes number.
  - {particles.density: [0.0025], run.strain: [4.0], forces.contact.friction: [1.0],
     volume_fraction: [0.53, 0.55, 0.56, 0.565, 0.57, 0.575]}
  - {particles.density: [0.0025], run.strain: [4.0], forces.contact.friction: [1.0],
     volume_fraction: [0.47, 0.50]}
