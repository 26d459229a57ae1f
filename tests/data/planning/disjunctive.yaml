# Planner test (bimanual robot, kitchen scene): a disjunctive duration. H1 moves the Bottle 9 cm
# up and 9 cm outwards (node mid: a 8 x 6 x 6 cm box around (0.62, 0.33, 1.04); it starts at
# (0.62, 0.24, 0.95)) and back into a box around its start position (node end), upright
# (axis_z within 20 degrees of world +z); only H1 moves.
# The first arc lasts either 0.1-0.5 s or 2-8 s, but mid's window [1.5, 20] rules out the
# short disjunct: only t_mid in [2, 8] is consistent, which the planner must find (a node
# reached within 0.5 s is pruned by its restrictions). Units: metres, seconds, degrees.
strategy: disjunctive
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: mid
    time: [1.5, 20]
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.30, 1.01], max: [0.66, 0.36, 1.07]}}
  - id: end
    time: [0, 30]
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.21, 0.92], max: [0.66, 0.27, 0.98]}}
arcs:
  - from: start                     # out and up, upright: short or long, only long fits mid's window
    to: mid
    duration: [[0.1, 0.5], [2, 8]]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
  - from: mid                       # back near the start, upright
    to: end
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
