# The complete points of a thicket sweep, exported by scripts/paper_figures.py --export:
# each point's summary and the P(theta) means its figures need (no HDF5 files).
points:
- name: point-0000
  status: complete
  set:
    particles.count: 1872
    forces.contact.friction: 0.0001
    volume_fraction: 0.635
  summary: point-0000.summary.yaml
  data: point-0000.json
- name: point-0001
  status: complete
  set:
    particles.count: 1872
    forces.contact.friction: 0.5
    volume_fraction: 0.575
  summary: point-0001.summary.yaml
  data: point-0001.json
- name: point-0002
  status: complete
  set:
    particles.count: 1872
    forces.contact.friction: 10.0
    volume_fraction: 0.545
  summary: point-0002.summary.yaml
  data: point-0002.json
- name: point-0003
  status: complete
  set:
    particles.count: 1872
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.53
  summary: point-0003.summary.yaml
  data: point-0003.json
- name: point-0004
  status: complete
  set:
    particles.count: 1872
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.55
  summary: point-0004.summary.yaml
  data: point-0004.json
