strategy: grasp_release
nodes:
  - id: start
  - id: grasped
    attach: [{object: Block, to: H1}]
  - id: placed
    detach: [Block]
  - id: end
arcs:
  - {from: start, to: grasped}
  - {from: grasped, to: placed, allowed_contacts: [[Block, Table]], contact_depth: 0.002}
  - {from: placed, to: end}
