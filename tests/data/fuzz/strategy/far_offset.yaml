# a region offset beyond the workspace bound
strategy: far_offset
nodes:
  - id: start
  - id: end
arcs:
  - from: start
    to: end
    constraints:
      - {object: H1, quantity: position,
         region: {type: sphere, frame: world, offset: {xyz: [1e308, 0, 0]}, radius: [0, 1]}}
