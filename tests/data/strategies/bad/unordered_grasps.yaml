strategy: bad
# two parallel branches: which of the grasp and the release comes first is not fixed
nodes:
  - id: start
  - id: a
    attach: [{object: Block, to: H1}]
  - id: b
    detach: [Block]
  - id: end
arcs:
  - {from: start, to: a}
  - {from: start, to: b}
  - {from: a, to: end}
  - {from: b, to: end}
