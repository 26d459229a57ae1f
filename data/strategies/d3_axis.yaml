# Move a held object parallel to a coordinate axis and pass an area (paper, experiment D3), with
# the bimanual robot in the kitchen scene. The Cup, held upright by H2, starts with its centre at
# (0.62, -0.235, 0.93), 18 cm above the table top (z 0.75). Three arcs, only H2 moving:
#   1. start -> down: lower the Cup straight down, parallel to world z (its centre within 3 mm of
#      the vertical through its start), until its centre is 8 cm above Table.top (its bottom 3 cm
#      above the top): down is the 6 mm cube where the vertical meets the line of arcs 2 and 3;
#   2. down -> via: slide it inwards parallel to world y, its centre kept within 3 mm of the line
#      x = 0.62, z = 0.83 (a 6 x 6 mm box along y), to pass the area via (a 4 x 4 x 2 cm box
#      around (0.62, -0.13, 0.83) on the table);
#   3. via -> end: slide on along the same line to the target, centre y in [-0.06, -0.02].
# On every arc the Cup stays upright, its axis within 5 degrees of world +z (as in D2.2); the
# paper gives no orientation constraint for D3, nor its figure: the line, the area and the
# vertical first arc (the paper plans the motion on the table only) are ours. The Cup (radius
# 4 cm), the hand and the arm stay clear of the Table, the Box and the Can (at (0.82, -0.10)).
# Regions are in the Table.top frame (centre of the top face at (0.60, 0, 0.75), axes as the
# world's) unless written in the world frame. Units: metres, seconds, degrees.
strategy: d3_axis
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: down
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.017, -0.238, 0.077], max: [0.023, -0.232, 0.083]}}
  - id: via
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.0, -0.15, 0.07], max: [0.04, -0.11, 0.09]}}
  - id: end
    time: [0, 40]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.017, -0.06, 0.077], max: [0.023, -0.02, 0.083]}}
arcs:
  - from: start                     # straight down, parallel to world z
    to: down
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: cylinder, frame: Table.top, offset: {xyz: [0.02, -0.235, 0]},
                  radius: [0, 0.003], z: [0.077, 0.19]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
  - from: down                      # inwards parallel to world y, to pass the area via
    to: via
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.017, -0.238, 0.077], max: [0.023, -0.02, 0.083]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
  - from: via                       # on along the same line to the target
    to: end
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.017, -0.238, 0.077], max: [0.023, -0.02, 0.083]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
