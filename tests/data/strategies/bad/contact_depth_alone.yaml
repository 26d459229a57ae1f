strategy: bad
nodes:
  - id: start
  - id: end
arcs:
  - from: start
    to: end
    contact_depth: 0.01
