# The complete points of a thicket sweep, exported by scripts/paper_figures.py --export:
# each point's summary and the P(theta) means its figures need (no HDF5 files).
points:
- name: point-0000
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.63
    forces.contact.restitution: 0.0
    forces.contact.stiffness: 1000000.0
  summary: point-0000.summary.yaml
  data: point-0000.json
- name: point-0001
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.63
    forces.contact.restitution: 0.0
    forces.contact.stiffness: 10000000.0
  summary: point-0001.summary.yaml
  data: point-0001.json
