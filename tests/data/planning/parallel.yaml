# Planner test (bimanual robot, kitchen scene), D1-like: both arms each move their held object,
# one after the other, in an order the planner must choose. Two parallel chains from start to
# end, one per arm:
#   start -> b0 -> b1 -> end: H1 lifts the Bottle 10 cm (into a box around (0.62, 0.24, 1.05))
#     between b0 and b1, upright; before b0 and after b1 this chain lets only H2 move;
#   start -> c0 -> c1 -> end: H2 brings the Cup 10 cm up and inwards (into a box around
#     (0.62, -0.16, 1.00)) between c0 and c1, upright; before c0 and after c1 only H1 may move.
# The groups allowed at a time are those every arc covering it allows, so H1 can move only
# while the H2 chain idles and vice versa: the arms move one after another (b1 <= c0 or
# c1 <= b0), the switch time unknown. Node constraints at the targets b1 and c1 only. The
# hands never move. Units: metres, seconds, degrees.
strategy: parallel
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: b0
  - id: b1
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.20, 1.02], max: [0.66, 0.28, 1.08]}}
  - id: c0
  - id: c1
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: world, min: [0.58, -0.19, 0.97], max: [0.66, -0.13, 1.03]}}
  - id: end
    time: [0, 30]
arcs:
  - from: start                     # H1 waits (H2 may move)
    to: b0
    duration: [0, 20]
    moving: [H2]
  - from: b0                        # H1 lifts the Bottle, upright
    to: b1
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: b1                        # H1 done (H2 may move)
    to: end
    duration: [0, 20]
    moving: [H2]
  - from: start                     # H2 waits (H1 may move)
    to: c0
    duration: [0, 20]
    moving: [H1]
  - from: c0                        # H2 brings the Cup up and inwards, upright
    to: c1
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: c1                        # H2 done (H1 may move)
    to: end
    duration: [0, 20]
    moving: [H1]
