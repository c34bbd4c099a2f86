# The complete points of a thicket sweep, exported by scripts/paper_figures.py --export:
# each point's summary and the P(theta) means its figures need (no HDF5 files).
points:
- name: point-0000
  status: complete
  set:
    integrator.multiple_timestep.inner: contact
    forces.contact.friction: 0.0001
    volume_fraction: 0.62
  summary: point-0000.summary.yaml
  data: point-0000.json
- name: point-0001
  status: complete
  set:
    integrator.multiple_timestep.inner: contact
    forces.contact.friction: 0.0001
    volume_fraction: 0.635
  summary: point-0001.summary.yaml
  data: point-0001.json
- name: point-0003
  status: complete
  set:
    integrator.multiple_timestep.inner: contact
    forces.contact.friction: 0.1
    volume_fraction: 0.615
  summary: point-0003.summary.yaml
  data: point-0003.json
