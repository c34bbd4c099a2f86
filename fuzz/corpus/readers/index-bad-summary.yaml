points:
- {name: p, status: complete, set: [1, 2], summary: ../missing.yaml}
#--summary
[1, {mean: x}, : ]
