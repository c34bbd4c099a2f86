a: &x {b: *x}
run: !!binary "AAAA"
particles: {count: 1e400}
	