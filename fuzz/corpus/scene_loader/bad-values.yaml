seed: -1
particles: {count: 0, diameters: [1.0, 1.0]}
volume_fraction: 0.9
run: {strain: 2.0, steps: 3}
observers: [{type: nope}, {type: rheology}]
