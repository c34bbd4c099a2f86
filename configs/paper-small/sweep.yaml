# The reduced reproduction of the seed paper's measurements in the hard-sphere limit
# (docs/reproduction.md), one command:
#   thicket sweep configs/paper-small/sweep.yaml --jobs 2
#   /usr/bin/python3 scripts/paper_figures.py configs/paper-small/results/index.yaml
# 500 spheres, 6 strain units of averaging after 1 of warm-up (in which k_n settles at a mean
# overlap of 1e-4 d_s, base.yaml), 6 friction coefficients x 8-9 volume fractions from about
# phi_J(mu) - 0.1 (Fig. 3's second regime) up to within ~0.005 of the hard-sphere phi_J(mu)
# that the convergence study found (docs/speed-accuracy.md, "The hard-sphere limit"), and the
# critical load model scan (Figs. 4b,c): 78 points. Measured: see docs/reproduction.md.
base: base.yaml
output: results
grid:
  # Figs. 1-3 and 4a. The frictionless series ends within 0.011 of its phi_J (about 0.645 for
  # 500 rigid spheres) at three flowing points (0.635, 0.638 below, 0.64), for the paper's Z_J
  # extrapolation.
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.52, 0.55, 0.58, 0.60, 0.62, 0.63, 0.635, 0.64, 0.643]}
  # mu = 0.1: phi_J is about 0.6225 (0.62 needed the k_n bound): the last point, 0.625 before,
  # is 0.6175, replaced in place so that no point's number changes.
  - {forces.contact.friction: [0.1], volume_fraction: [0.50, 0.54, 0.57, 0.59, 0.60, 0.61, 0.615, 0.62, 0.6175]}
  - {forces.contact.friction: [0.2], volume_fraction: [0.50, 0.53, 0.56, 0.58, 0.59, 0.60, 0.605, 0.61]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.48, 0.51, 0.54, 0.56, 0.57, 0.575, 0.58, 0.585]}
  - {forces.contact.friction: [1.0], volume_fraction: [0.47, 0.50, 0.53, 0.55, 0.56, 0.565, 0.57, 0.575]}
  - {forces.contact.friction: [10.0], volume_fraction: [0.46, 0.49, 0.52, 0.53, 0.54, 0.545, 0.55, 0.555]}
  # Figs. 4b,c: the critical load model at mu = 0.5, the onset stress sigma* = F_CLM/(1.5 pi d^2)
  # against the stress the flow sets (eta_s ~ 20-150 here at shear rate 1).
  - {forces.contact.friction: [0.5], volume_fraction: [0.54],
     forces.contact.critical_load: [1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.52, 0.56],
     forces.contact.critical_load: [3.0, 30.0, 300.0, 3000.0]}
  # The frictional fraction changes between F_CLM = 30 and 300 (sigma/sigma* ~ 15 to 0.3).
  - {forces.contact.friction: [0.5], volume_fraction: [0.54], forces.contact.critical_load: [60.0, 150.0, 200.0]}
  - {forces.contact.friction: [0.5], volume_fraction: [0.52, 0.56], forces.contact.critical_load: [100.0, 150.0, 200.0]}
  # Added after the first 9 frictionless points (appended, so that no point's number changes):
  # at 0.643 the stiffness rule ran into its bound (jammed or nearly, for 500 rigid spheres; left
  # out of the fits), which left two flowing points within 0.011 of phi_J = 0.645.
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.638]}
  # Appended after the full set (76 points): the frictionless series had only three points
  # beyond delta phi = 0.06, too few for Fig. 3's second exponent; two more far from jamming.
  - {forces.contact.friction: [1.0e-4], volume_fraction: [0.49, 0.46]}
