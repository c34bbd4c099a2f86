box: {size: [4, 4, 4]}
particles:
  explicit:
    - {position: [1, 1, 1], diameter: 1.0}
    - {position: [2.2, 1, 1], diameter: 1.4, velocity: [0, 0, 0]}
flow: {shear_rate: 0.0}
forces: {contact: {stiffness: 1000, friction: 0.3}}
run: {steps: 10}
observers:
  - {type: force_network, every: {steps: 2}, keep_contacts: true}
  - {type: force_distribution, every: {steps: 5}}
