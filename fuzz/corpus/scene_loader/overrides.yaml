#--set run.steps=100
#--set forces.contact.stiffness=2e4
#--set observers[0].every.steps=10
#--set observers[1]={type: coordination, name: z2, every: {steps: 5}}
seed: 3
particles: {count: 50, diameters: [1.0, 1.4], volume_ratio: [1, 2]}
volume_fraction: 0.2
flow: {shear_rate: 0.5}
forces: {contact: {stiffness: 1.0e4, damping: 0.1}, drag: {}}
run: {strain: 1.0}
observers:
  - {type: rheology, every: {strain: 0.1}}
