# Powerful pouring (paper, experiment B, fig. 9): the sub-strategy that replaces the tilting
# arc of pour_in in powerful_pouring.yaml. The bottle (held by H1) is placed at a greater
# distance from the cup, tilted there, moved very fast and straight to the cup while keeping
# its orientation, and moved back (up, away from the cup) while its opening stays above the cup
# opening. Its start is pour_in's above_cup node, its target pour_in's tilted node; its windows
# count from its own start. Units: metres, seconds, degrees.
#
# Fig. 9 is a picture we do not have; where this reading fills it in or departs from it:
# - "Straight to the cup" is a slab 6 cm thick through the cup's axis (|y| <= 3 cm in the frame
#   of Cup.opening): the tilted bottle comes along the cup's x axis, from either side. The
#   planner's segment before the fast arc ends where the slab already holds (the arc covers
#   its first node), so the bottle is tilted in the slab; "keeping its orientation" keeps the
#   tilt within the same 70-100 degree band.
# - "Very fast" is the fast arc's 0.1-0.6 s with the opening's speed at most 2 m/s. The paper
#   left velocity and acceleration to the robot controller; here the velocity bound is planned.
# - "Farther away" is 12-20 cm from the cup's axis, and the tilt keeps the opening 8-20 cm
#   from it: from 25-30 cm the fast arc often has no way to the cup within 0.6 s.
# - Over the cup (the fast arc, at_cup and the way back) the opening stays 10-30 cm above the
#   cup opening: lower, the almost horizontal bottle or the hand holding it meets the cup's rim
#   or the other hand.
# - The arcs' durations imply the window of tilted_away (at most 5 + 4 s) and the 1-12 s that
#   powerful_pouring.yaml gives the whole sub-strategy (1.4-12 s: moving back takes at most
#   2.4 s): the planner drops such implied durations, which would otherwise join the
#   sub-strategy's start to its later nodes and keep it from splitting the sub-strategy at its
#   constrained nodes and planning it one arc at a time, as the paper plans A, B and C.
strategy: pouring
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: away
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0.12, 0.20], z: [0.05, 0.25]}}
  - id: tilted_away
    time: [0, 10]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [70, 100]}}
  - id: at_cup
    constraints:
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.10, 0.30]}}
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
         region: {type: cylinder, frame: Cup.opening, radius: [0.08, 0.20], z: [0.0, 0.30]}}
  - from: tilted_away               # very fast and straight to the cup, orientation kept
    to: at_cup
    duration: [0.1, 0.6]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [70, 100]}}
      - {object: Bottle.opening, quantity: position,
         region: {type: box, frame: Cup.opening, min: [-0.20, -0.03, 0.10], max: [0.20, 0.03, 0.30]}}
      - {object: Bottle.opening, quantity: velocity,
         region: {type: sphere, frame: world, radius: [0, 2.0]}}
  - from: at_cup                    # back, up and away along the jet, still above the cup
    to: end
    duration: [0.3, 2.4]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [60, 110]}}
      - {object: Bottle.opening, quantity: position,
         region: {type: cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.10, 0.30]}}
