# Planner test (bimanual robot, kitchen scene): the smallest sequential strategy. H1 lifts the
# Bottle about 11 cm up and towards the middle (node a: a 8 x 6 x 6 cm box around
# (0.62, 0.16, 1.03); the Bottle starts at (0.62, 0.24, 0.95)) and brings it back into a box
# around its start position (node end), keeping it upright (axis_z within 20 degrees of world
# +z) on both arcs. Only H1 moves; the Cup (H2) and both hands hold still. The start satisfies
# the first arc's constraints. Units: metres, seconds, degrees.
strategy: sequential
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: a
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.13, 1.00], max: [0.66, 0.19, 1.06]}}
  - id: end
    time: [0, 30]
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.21, 0.92], max: [0.66, 0.27, 0.98]}}
arcs:
  - from: start                     # up and towards the middle, upright
    to: a
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
  - from: a                         # back near the start, upright
    to: end
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
