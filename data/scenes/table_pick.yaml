# Pick-and-place scene for data/robots/bimanual_lwr.yaml (data/strategies/pick_place.yaml): a cup
# stands free on the table (not held), a box stands on the table to its right (world -y) and the
# target area lies beyond the box, so that the cup carried from its place to the target passes over
# the box. Table top at z = 0.75, box top at z = 0.85. At the robot's start configuration the right
# hand (H2) is at (0.62, -0.235, 0.93), palm towards world +y, fingers forward, partly above the box
# (its lowest point about 2.5 cm above the box's top); the left hand (H1, held still by the strategy)
# is at (0.62, 0.235, 0.93).
# Units: metres, degrees.
objects:
  Table:
    pose: {xyz: [0.60, 0.0, 0.73]}
    shape: {box: [0.6, 1.2, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
      # where the cup stands at the start: the table top below the cup's axis, world (0.55, 0.05, 0.75)
      cup_spot: {xyz: [-0.05, 0.05, 0.02]}
      # the centre of the target area on the table top, world (0.55, -0.36, 0.75)
      target: {xyz: [-0.05, -0.36, 0.02]}
  Box:                              # the obstacle between the cup and the target, 10 cm tall
    pose: {xyz: [0.55, -0.19, 0.80]}
    shape: {box: [0.14, 0.08, 0.10]}
    features:
      top: {xyz: [0, 0, 0.05]}
  Cup:                              # stands on the table top (its bottom at z = 0.75)
    pose: {xyz: [0.55, 0.05, 0.80]}
    shape: {cylinder: {radius: 0.04, length: 0.10}}
    features:
      opening: {xyz: [0, 0, 0.05]}
