# Slide a held object on the table top, orientation free about the vertical axis (paper,
# experiment D2.2), with the bimanual robot in the kitchen scene. The same task as D2.1
# (data/strategies/d2_1_slide.yaml: same start, nodes, regions and durations, so the rows
# compare); only the orientation constraint differs. The Cup, held upright by H2, starts 13 cm
# above the table top (its bottom at z 0.88, the top at z 0.75). Three arcs, only H2 moving:
#   1. start -> down: bring the Cup down to the table, its bottom 2-4 cm above the top (the Cup
#      origin, its centre, 7-9 cm above Table.top), within 3 cm of its start position in x, y;
#   2. down -> via: slide it inwards and forwards, its bottom kept 2-4 cm above the top over
#      the table, to pass the point via (a 3 x 3 x 2 cm box around (0.66, -0.13) on the table);
#   3. via -> end: slide on to the target (a 4 x 4 x 2 cm box around (0.56, -0.04)).
# On every arc the Cup stays upright, its axis within 5 degrees of world +z, and may turn freely
# about the vertical (D2.1 keeps the whole orientation within 5 degrees of rpy (0, 0, 90)
# instead). The paper states "rotation around the z-axis is permitted"; we read the 5 degree cone
# as the same tolerance D2.1 gives roll and pitch. The Cup (radius 4 cm), the hand and the arm
# stay clear of the Table, the Box and the Can (which stands at (0.82, -0.10)).
# Regions are in the Table.top frame (centre of the top face, axes as the world's) unless
# written in the world frame. Units: metres, seconds, degrees.
strategy: d2_2_slide
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: down
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.01, -0.265, 0.07], max: [0.05, -0.205, 0.09]}}
  - id: via
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.045, -0.145, 0.07], max: [0.075, -0.115, 0.09]}}
  - id: end
    time: [0, 40]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.06, -0.06, 0.07], max: [-0.02, -0.02, 0.09]}}
arcs:
  - from: start                     # down to the table, upright, free about the vertical
    to: down
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
  - from: down                      # slide to the point via, just above the top
    to: via
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.25, -0.55, 0.07], max: [0.25, 0.55, 0.09]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
  - from: via                       # slide on to the target, just above the top
    to: end
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.25, -0.55, 0.07], max: [0.25, 0.55, 0.09]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
