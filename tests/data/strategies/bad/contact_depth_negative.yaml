strategy: bad
nodes:
  - id: start
  - id: end
arcs:
  - from: start
    to: end
    allowed_contacts: [[G1, Block]]
    contact_depth: -0.01
