# Bimanual pour-in (paper, section V.B and experiment A, fig. 3). The opened bottle is held by
# H1, the empty cup by H2. Five sequential arcs:
#   1. place the cup where the pour-in can be done, clear of obstacles (approximated by a
#      workspace box in front of the torso), keeping it upright;
#   2. bring the bottle opening above the cup opening, the bottle upright (no spilling);
#   3. tilt the bottle, its opening kept in a cylinder above the cup opening;
#   4. erect the bottle, its opening still above the cup opening;
#   5. bring the bottle back, upright.
# The cylinder is the predefined region for all cups (inner radius 0, centred at the cup
# opening); the bottle's cones are in the world frame. It reaches 30 cm above the cup opening:
# a 25 cm bottle held upright must have its opening that high to clear the cup (a lower top,
# such as 12 cm, leaves no collision-free upright pose above the cup). Units: metres, seconds, degrees.
strategy: pour_in
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: cup_placed
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: world, min: [0.35, -0.30, 0.95], max: [0.65, 0.05, 1.25]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 10]}}
  - id: above_cup
    time: [0, 20]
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
  - from: start                     # 1. place the cup
    to: cup_placed
    duration: [1, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 10]}}
  - from: cup_placed                # 2. bottle opening above the cup opening, upright
    to: above_cup
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: above_cup                 # 3. tilt, the opening above the cup opening
    to: tilted
    duration: [1, 8]
    moving: [H1]
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 135]}}
  - from: tilted                    # 4. erect, the opening above the cup opening
    to: erected
    duration: [1, 8]
    moving: [H1]
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 135]}}
  - from: erected                   # 5. back to the start pose, upright
    to: end
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
