#--set observers[99999999999999999999].x=1
run: {steps: 1}
particles: {count: 2}
volume_fraction: 0.1
