# Sub-strategy of ../sub_strategy.yaml (bimanual robot, kitchen scene): H1 carries the raised
# Bottle about 9 cm inwards (node over: a box around (0.62, 0.145, 1.04), reached 0.5-10 s after
# this strategy's start) and lowers it about 9 cm (target node: a box around (0.62, 0.145,
# 0.95)), upright. Inlined into an arc F -> T: its start merges into F (its constraint, the
# Bottle upright, is appended to F's), its target into T (the lowered box is appended to T's),
# over becomes side_step/over, and the windows of over and of the target, relative to this
# strategy's start, become arcs F -> side_step/over [0.5, 10] and F -> T [0, 15].
# Units: metres, seconds, degrees.
strategy: side_step
robot: ../../../../data/robots/bimanual_lwr.yaml
scene: ../../../../data/scenes/kitchen.yaml
nodes:
  - id: start
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
  - id: over
    time: [0.5, 10]
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.12, 1.00], max: [0.66, 0.17, 1.08]}}
  - id: end
    time: [0, 15]
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.11, 0.93], max: [0.66, 0.18, 0.97]}}
arcs:
  - from: start                     # inwards, upright
    to: over
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
  - from: over                      # down, upright
    to: end
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
