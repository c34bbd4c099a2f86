seed: 1
particles: {count: 5}
volume_fraction: 0.3
forces:
  contact: {stifness: 1.0e4}
run: {strain: 2.0}
