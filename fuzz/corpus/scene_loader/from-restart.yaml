particles: {from: previous.h5}
flow: {shear_rate: 1.0, stokes_number: 0.05}
compression: {rate: 0.1}
volume_fraction: 0.58
forces: {contact: {stiffness: auto, auto_stiffness: {overlap: 1.0e-3, until: 0.5}}, lubrication: {model: full, gap_min: 0.01}}
integrator: {timestep: auto, threads: 2}
run: {strain: 2.0}
output: {file: out.h5, overwrite: true}
plugins: [libmyobserver.so]
observers:
  - {type: mobilization, at: {strains: [0.6, 1.0, 1.5]}, after: {strain: 0.6}}
