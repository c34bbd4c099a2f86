# The complete points of a thicket sweep, exported by scripts/paper_figures.py --export:
# each point's summary and the P(theta) means its figures need (no HDF5 files).
points:
- name: point-0000
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.62
    forces.contact.stiffness: 9.0e6
  summary: point-0000.summary.yaml
  data: point-0000.json
- name: point-0001
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.635
    forces.contact.stiffness: 5.0e7
  summary: point-0001.summary.yaml
  data: point-0001.json
- name: point-0002
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.58
    forces.contact.stiffness: 4.4e7
  summary: point-0002.summary.yaml
  data: point-0002.json
- name: point-0003
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.62
    forces.contact.stiffness: 9.0e6
    integrator.multiple_timestep.touching_pairs: inner
  summary: point-0003.summary.yaml
  data: point-0003.json
- name: point-0004
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.62
    forces.contact.stiffness: 9.0e6
    integrator.multiple_timestep.touching_pairs: outer
  summary: point-0004.summary.yaml
  data: point-0004.json
- name: point-0005
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.635
    forces.contact.stiffness: 5.0e7
    integrator.multiple_timestep.touching_pairs: inner
  summary: point-0005.summary.yaml
  data: point-0005.json
- name: point-0006
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.635
    forces.contact.stiffness: 5.0e7
    integrator.multiple_timestep.touching_pairs: outer
  summary: point-0006.summary.yaml
  data: point-0006.json
- name: point-0007
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.58
    forces.contact.stiffness: 4.4e7
    integrator.multiple_timestep.touching_pairs: inner
  summary: point-0007.summary.yaml
  data: point-0007.json
- name: point-0008
  status: complete
  set:
    forces.contact.friction: 0.5
    volume_fraction: 0.58
    forces.contact.stiffness: 4.4e7
    integrator.multiple_timestep.touching_pairs: outer
  summary: point-0008.summary.yaml
  data: point-0008.json
- name: point-0009
  status: complete
  set:
    seed: 2
    forces.contact.friction: 0.5
    volume_fraction: 0.58
    forces.contact.stiffness: 4.4e7
  summary: point-0009.summary.yaml
  data: point-0009.json
- name: point-0010
  status: complete
  set:
    seed: 2
    forces.contact.friction: 0.5
    volume_fraction: 0.58
    forces.contact.stiffness: 4.4e7
    integrator.multiple_timestep.touching_pairs: inner
  summary: point-0010.summary.yaml
  data: point-0010.json
