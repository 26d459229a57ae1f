# Demonstration variant of kitchen_standing.yaml (for data/robots/bimanual_lwr.yaml): the scene in
# which the one-arm pour-in into a standing cup is demonstrated. A wider, lower cup and other
# obstacles in other places; demo-gen moves the cup within --task-area for each demonstration.
objects:
  Table:
    pose: {xyz: [0.60, 0.0, 0.73]}
    shape: {box: [0.6, 1.2, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
  Vase:
    pose: {xyz: [0.82, -0.05, 0.875]}
    shape: {cylinder: {radius: 0.05, length: 0.25}}
  Book:
    pose: {xyz: [0.45, -0.32, 0.77], rpy_deg: [0, 0, 10]}
    shape: {box: [0.20, 0.14, 0.04]}
  Cup:
    pose: {xyz: [0.50, 0.05, 0.795]}
    shape: {cylinder: {radius: 0.045, length: 0.09}}
    features:
      opening: {xyz: [0, 0, 0.045]}
  Bottle:
    shape: {cylinder: {radius: 0.035, length: 0.25}}
    features:
      opening: {xyz: [0, 0, 0.125]}
    held_by: H1
    grasp: {xyz: [-0.005, -0.02, 0], rpy_deg: [90, 0, 0]}
