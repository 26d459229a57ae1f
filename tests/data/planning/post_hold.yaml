# Post-processing test (shortcutting, time parameterisation; bimanual robot, kitchen scene): H1
# moves the Bottle out to a 6 mm box around (0.4815, 0.6184, 0.8959) (node `lifted`: where the
# tests' hand-made staircase path turns, at its tick 200; the Bottle starts at (0.62, 0.24,
# 0.95)) and back, keeping it upright (axis_z within 30 degrees of world +z); the Cup (H2) and
# both hands hold still. The first arc lasts at least 2 s, so a timing faster than that waits at
# `lifted`, whose constraint is split onto a [0, 0] arc. The tests build the path by hand
# (tests/planning/hand_made_plan.h). Units: metres, seconds, degrees.
strategy: post_hold
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: lifted
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.4785, 0.6154, 0.8929], max: [0.4845, 0.6214, 0.8989]}}
  - id: end
    time: [0, 30]
arcs:
  - from: start                     # out, upright, at least 2 s
    to: lifted
    duration: [2, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: lifted                    # back, upright
    to: end
    duration: [0.2, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
