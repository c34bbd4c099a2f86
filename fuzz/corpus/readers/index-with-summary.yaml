points:
- name: point-0000
  status: complete
  set:
    forces.contact.friction: 0.0001
    volume_fraction: 0.63
  summary: point-0000.summary.yaml
- name: point-0001
  status: failed
  set: {volume_fraction: 0.64}
  summary: point-0001.summary.yaml
#--summary
coordination:
  Z: {mean: 4.19, stderr: 0.0106, samples: 301}
rheology:
  eta_s: {mean: 120.5, stderr: 3.2, samples: 301}
  stress_contact:
    xy: {mean: 1.5, stderr: 0.1, samples: 301}
run:
  status: complete
  steps: 123456
  wall_seconds: 12.5
