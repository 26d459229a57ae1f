strategy: bad
nodes:
  - id: start
  - id: grasped
    attach: [{object: Block}]
  - id: end
arcs:
  - {from: start, to: grasped}
  - {from: grasped, to: end}
