# Planner test (bimanual robot, kitchen scene): hierarchy. H1 raises the Bottle about 9 cm
# (node lifted: a box around (0.62, 0.24, 1.04)), then the arc lifted -> end is the
# sub-strategy sub/side_step.yaml (inwards about 9 cm, then down about 9 cm). Expanded
# (hierarchy.h): nodes start, lifted, side_step/over, end; lifted gets the sub-strategy's start
# constraint (Bottle upright), end its target box; the sub-strategy's windows become arcs
# lifted -> side_step/over [0.5, 10] and lifted -> end [0, 15]; this arc's own duration,
# moving set and constraint become an arc lifted -> end [2, 20], moving [H1], Bottle within
# 25 degrees of upright. Only H1 moves. Units: metres, seconds, degrees.
strategy: sub_strategy
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: lifted
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.20, 1.01], max: [0.66, 0.28, 1.07]}}
  - id: end
    time: [0, 40]
arcs:
  - from: start                     # raise, upright
    to: lifted
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 20]}}
  - from: lifted                    # the sub-strategy: inwards, then down
    to: end
    strategy: sub/side_step.yaml
    duration: [2, 20]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 25]}}
