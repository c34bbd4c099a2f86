points:
- {status: complete}
- {status: complete, name: [a], summary: {x: 1}}
