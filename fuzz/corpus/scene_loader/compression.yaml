accuracy: fast
particles: {count: 40}
volume_fraction: 0.62
compression: {start: 0.4, rate: 0.5}
flow: {shear_rate: 1.0}
forces: {contact: {friction: 0.5}, lubrication: {}, drag: {}}
run: {strain: 2}
observers: [{type: rheology, every: {strain: 0.1}, after: {strain: 1.0}}]
