# Powerful pouring (paper, experiment B, fig. 9): the sub-strategy that replaces the tilting
# arc of pour_in in powerful_pouring.yaml. The bottle (held by H1) is placed at a greater
# distance from the cup, tilted there, moved very fast and straight to the cup while keeping
# its orientation, and moved back (up, away from the cup) while its opening stays above the cup
# opening. Its start is pour_in's above_cup node, its target pour_in's tilted node; its windows
# count from its own start. Units: metres, seconds, degrees.
strategy: pouring
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: away
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0.12, 0.25], z: [0.05, 0.25]}}
  - id: tilted_away
    time: [0, 10]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [70, 100]}}
  - id: at_cup
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
  - id: end
arcs:
  - from: start                     # place the bottle farther away, upright
    to: away
    duration: [0.5, 5]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 30]}}
  - from: away                      # tilt it there, the opening kept away from the cup
    to: tilted_away
    duration: [0.5, 4]
    moving: [H1]
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0.08, 0.30], z: [0.0, 0.30]}}
  - from: tilted_away               # very fast and straight to the cup, orientation kept
    to: at_cup
    duration: [0.1, 0.6]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [70, 100]}}
      - {object: Bottle.opening, quantity: position,
         region: {type: box, frame: Cup.opening, min: [-0.30, -0.03, 0.02], max: [0.30, 0.03, 0.30]}}
      - {object: Bottle.opening, quantity: velocity,
         region: {type: sphere, frame: world, radius: [0, 2.0]}}
  - from: at_cup                    # back, up and away along the jet, still above the cup
    to: end
    duration: [0.3, 3]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [60, 110]}}
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.30]}}
