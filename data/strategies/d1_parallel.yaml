# Move two held objects with both arms (paper, experiment D1), with the bimanual robot in the
# kitchen scene: H1 brings the Bottle and H2 the Cup from their start places at the sides of the
# table to a place each near the middle of the table, as to prepare a pour-in. Two parallel
# chains from start to end, one per arm:
#   start -> b0 -> b1 -> end: H1 brings the Bottle (centre at (0.62, 0.24, 0.95) at the start)
#     17 cm inwards and 7 cm up, into a 6 cm box around (0.62, 0.07, 1.02), between b0 and b1,
#     upright; before b0 and after b1 this chain lets only H2 move;
#   start -> c0 -> c1 -> end: H2 brings the Cup (centre at (0.62, -0.235, 0.93) at the start)
#     17 cm inwards, 7 cm back and 8 cm down, into a 6 cm box around (0.55, -0.065, 0.85) (its
#     bottom 5 cm above the table top), between c0 and c1, upright; before c0 and after c1 only
#     H1 may move.
# The groups allowed at a time are those every arc covering it allows, so H1 can move only
# while the H2 chain idles and vice versa: the arms move one after the other (b1 <= c0 or
# c1 <= b0), and the order and the switch time are left to the planner. The paper's D1 has no
# node constraints at all; its figure is not available to us, so the targets, their place and
# the 30 degree upright cones (an open bottle and a cup are carried) are ours, and the node
# constraints at the targets b1 and c1 are the only ones (b0, c0 and end are unconstrained).
# Each move takes 0.5-4 s, a wait at most 8 s, the whole by 16 s: tighter bounds than D2's,
# as the search for the switch time is several times faster in the smaller time range (with
# D2's 10 s moves, 20 s waits and 40 s it took a median 4 s instead of 1.5 s).
# The hands never move. Regions are in the world frame. Units: metres, seconds, degrees.
strategy: d1_parallel
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: b0
  - id: b1
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.59, 0.04, 0.99], max: [0.65, 0.10, 1.05]}}
  - id: c0
  - id: c1
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: world, min: [0.52, -0.095, 0.82], max: [0.58, -0.035, 0.88]}}
  - id: end
    time: [0, 16]
arcs:
  - from: start                     # H1 waits (H2 may move)
    to: b0
    duration: [0, 8]
    moving: [H2]
  - from: b0                        # H1 brings the Bottle inwards, upright
    to: b1
    duration: [0.5, 4]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: b1                        # H1 done (H2 may move)
    to: end
    duration: [0, 8]
    moving: [H2]
  - from: start                     # H2 waits (H1 may move)
    to: c0
    duration: [0, 8]
    moving: [H1]
  - from: c0                        # H2 brings the Cup inwards and down, upright
    to: c1
    duration: [0.5, 4]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: c1                        # H2 done (H1 may move)
    to: end
    duration: [0, 8]
    moving: [H1]
