# The points of a thicket sweep.
points:
  - {name: point-0000, status: complete, set: {volume_fraction: 0.5, forces.contact.friction: 0.5}, summary: point-0000.summary.yaml}
  - {name: point-0001, status: complete, set: {volume_fraction: 0.55, label: dense}, summary: point-0000.summary.yaml}
  - {name: point-0002, status: pending, summary: point-0002.summary.yaml}
