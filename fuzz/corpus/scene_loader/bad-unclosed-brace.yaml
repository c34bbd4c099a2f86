seed: 1
particles: {count: 500, diameters: [1.0, 1.4]
volume_fraction: 0.3
run: {strain: 2.0}
