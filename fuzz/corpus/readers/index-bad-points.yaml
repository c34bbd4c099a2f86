points: 3
