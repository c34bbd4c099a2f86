#--set observers[7].x=1
#--set =3
#--set run..strain=1
run: {steps: 1}
particles: {count: 2}
volume_fraction: 0.1
