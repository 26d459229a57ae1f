# Bimanual pour-in with powerful pouring (paper, experiment B): pour_in.yaml with its third
# arc (tilting above the cup) replaced by the sub-strategy pouring.yaml. The arc also carries
# its own duration, which holds between the sub-strategy's start and target (the
# sub-strategy's arcs imply it, so the planner can still plan the sub-strategy arc by arc).
strategy: powerful_pouring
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
  - from: above_cup                 # 3. powerful pouring (sub-strategy)
    to: tilted
    strategy: pouring.yaml
    duration: [1, 12]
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
