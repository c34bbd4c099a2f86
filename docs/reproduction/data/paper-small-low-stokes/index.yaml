# The complete points of a thicket sweep, exported by scripts/paper_figures.py --export:
# each point's summary and the P(theta) means its figures need (no HDF5 files).
points:
- name: point-0000
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.53
  summary: point-0000.summary.yaml
  data: point-0000.json
- name: point-0001
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.54
  summary: point-0001.summary.yaml
  data: point-0001.json
- name: point-0002
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.545
  summary: point-0002.summary.yaml
  data: point-0002.json
- name: point-0003
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.55
  summary: point-0003.summary.yaml
  data: point-0003.json
- name: point-0004
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.555
  summary: point-0004.summary.yaml
  data: point-0004.json
- name: point-0005
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 0.5
    volume_fraction: 0.56
  summary: point-0005.summary.yaml
  data: point-0005.json
- name: point-0006
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 0.5
    volume_fraction: 0.57
  summary: point-0006.summary.yaml
  data: point-0006.json
- name: point-0007
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 0.5
    volume_fraction: 0.575
  summary: point-0007.summary.yaml
  data: point-0007.json
- name: point-0008
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 0.5
    volume_fraction: 0.58
  summary: point-0008.summary.yaml
  data: point-0008.json
- name: point-0009
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 0.5
    volume_fraction: 0.585
  summary: point-0009.summary.yaml
  data: point-0009.json
- name: point-0010
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.46
  summary: point-0010.summary.yaml
  data: point-0010.json
- name: point-0011
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.49
  summary: point-0011.summary.yaml
  data: point-0011.json
- name: point-0012
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 10.0
    volume_fraction: 0.52
  summary: point-0012.summary.yaml
  data: point-0012.json
- name: point-0013
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.53
  summary: point-0013.summary.yaml
  data: point-0013.json
- name: point-0014
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.55
  summary: point-0014.summary.yaml
  data: point-0014.json
- name: point-0015
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.56
  summary: point-0015.summary.yaml
  data: point-0015.json
- name: point-0016
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.565
  summary: point-0016.summary.yaml
  data: point-0016.json
- name: point-0017
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.57
  summary: point-0017.summary.yaml
  data: point-0017.json
- name: point-0018
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.575
  summary: point-0018.summary.yaml
  data: point-0018.json
- name: point-0019
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.47
  summary: point-0019.summary.yaml
  data: point-0019.json
- name: point-0020
  status: complete
  set:
    particles.density: 0.0025
    run.strain: 4.0
    forces.contact.friction: 1.0
    volume_fraction: 0.5
  summary: point-0020.summary.yaml
  data: point-0020.json
