# The full reproduction of the seed paper's measurements (docs/reproduction.md):
#   thicket sweep configs/paper/sweep.yaml --jobs 2          # or: mpirun -np K thicket sweep ...
#   /usr/bin/python3 scripts/paper_figures.py configs/paper/results/index.yaml
# 1872 spheres, 10 strain units of averaging after 2 of warm-up, 11 friction coefficients from
# 1e-4 to 10 with 10-11 volume fractions each from phi = 0.45 up to near phi_J(mu), and the critical load model
# scan at mu = 0.5 (phi = 0.54, with 0.50, 0.52 and 0.56 for Fig. 4c): 159 points. The volume
# fractions approach each phi_J(mu) that the reduced set (configs/paper-small) measured in the
# hard-sphere limit from the points near jamming (docs/reproduction.md: 0.645 at mu = 1e-4, 0.624
# at 0.1, 0.612 at 0.2, 0.595 at 0.5, 0.59 at 1, 0.584 at 10; 0.635 at 0.05, 0.605 at 0.3, 0.592 at
# 0.75 and 0.587 at 2 interpolated), up to where its densest flowing points were (at 500 spheres:
# 1872 move phi_J up by 0.001-0.003, its finite-size runs). Cost: see docs/reproduction.md (many
# hours on 2 cores; the points are independent, so K ranks take about 1/K of it).
base: base.yaml
output: results
grid:
  - {forces.contact.friction: [1.0e-4, 0.01], volume_fraction: [0.45, 0.50, 0.55, 0.58, 0.60, 0.62, 0.63, 0.635, 0.638, 0.64, 0.642]}
  - {forces.contact.friction: [0.05], volume_fraction: [0.45, 0.50, 0.55, 0.58, 0.60, 0.61, 0.62, 0.625, 0.628, 0.631, 0.633]}
  - {forces.contact.friction: [0.1], volume_fraction: [0.45, 0.50, 0.54, 0.57, 0.59, 0.60, 0.605, 0.61, 0.615, 0.6175, 0.62]}
  - {forces.contact.friction: [0.2], volume_fraction: [0.45, 0.50, 0.53, 0.56, 0.58, 0.59, 0.595, 0.60, 0.603, 0.605, 0.607]}
  - {forces.contact.friction: [0.3], volume_fraction: [0.45, 0.50, 0.53, 0.55, 0.57, 0.58, 0.585, 0.59, 0.593, 0.596, 0.599]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.45, 0.50, 0.52, 0.54, 0.56, 0.57, 0.575, 0.58, 0.583, 0.586, 0.589]}
  - {forces.contact.friction: [0.75], volume_fraction: [0.45, 0.50, 0.52, 0.54, 0.55, 0.56, 0.565, 0.57, 0.575, 0.578, 0.581]}
  - {forces.contact.friction: [1.0], volume_fraction: [0.45, 0.50, 0.51, 0.53, 0.55, 0.56, 0.563, 0.566, 0.569, 0.572, 0.575]}
  - {forces.contact.friction: [2.0], volume_fraction: [0.45, 0.50, 0.51, 0.53, 0.54, 0.55, 0.555, 0.558, 0.561, 0.564, 0.567]}
  - {forces.contact.friction: [10.0], volume_fraction: [0.45, 0.50, 0.52, 0.53, 0.54, 0.545, 0.55, 0.553, 0.556, 0.559]}
  # Figs. 4b,c: the critical load model at mu = 0.5; the onset stress sigma* = F_CLM/(1.5 pi d^2)
  # spans the stress the flow sets, from f ~ 0 to f ~ 1.
  - {forces.contact.friction: [0.5], volume_fraction: [0.54],
     forces.contact.critical_load: [1.0, 3.0, 10.0, 30.0, 60.0, 100.0, 150.0, 200.0, 250.0, 300.0, 1000.0, 3000.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.50, 0.52, 0.56],
     forces.contact.critical_load: [3.0, 10.0, 30.0, 60.0, 100.0, 150.0, 200.0, 300.0, 3000.0]}
