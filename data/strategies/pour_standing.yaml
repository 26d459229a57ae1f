# One-arm pour-in into a cup standing on the table (not held): the case where only the cup's own
# frame transfers. The opened bottle is held by H1 (the left arm); the cup stands wherever the
# scene puts it, so the demonstrations (demo-gen --task-area) show it at a new place each time.
# Four sequential arcs:
#   1. bring the bottle opening above the cup opening, the bottle upright (no spilling);
#   2. tilt the bottle, its opening kept in a cylinder above the cup opening;
#   3. erect the bottle, its opening still above the cup opening;
#   4. bring the bottle back, upright.
# The cylinder is the one of pour_in.yaml (centred at the cup opening, 3 cm radius, 2-30 cm
# above it: a 25 cm bottle held upright must have its opening that high to clear the cup).
# Units: metres, seconds, degrees.
strategy: pour_standing
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen_standing.yaml
nodes:
  - id: start
  - id: above_cup
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - id: tilted
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [60, 135]}}
  - id: erected
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - id: end
    time: [0, 60]
arcs:
  - from: start                     # 1. bottle opening above the cup opening, upright
    to: above_cup
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: above_cup                 # 2. tilt, the opening above the cup opening
    to: tilted
    duration: [1, 8]
    moving: [H1]
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 135]}}
  - from: tilted                    # 3. erect, the opening above the cup opening
    to: erected
    duration: [1, 8]
    moving: [H1]
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 135]}}
  - from: erected                   # 4. back, upright
    to: end
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
