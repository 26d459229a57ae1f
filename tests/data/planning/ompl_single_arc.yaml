# Single-arc strategy for the OMPL projected baseline (ompl_projected_planner_test): H1 moves the
# Bottle about 10 cm, from (0.62, 0.24, 0.95) at the start of kitchen.yaml to a 4 cm box centred
# at (0.60, 0.16, 1.00), while the bottle stays upright within 25 degrees. The box node is split
# onto a [0, 0] arc (the goal region): one arc of non-zero duration remains.
strategy: ompl_single_arc
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: in_box
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.58, 0.14, 0.98], max: [0.62, 0.18, 1.02]}}
arcs:
  - from: start
    to: in_box
    duration: [0.5, 20]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 25]}}
