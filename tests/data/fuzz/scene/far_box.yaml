# Pour-in scene for data/robots/bimanual_lwr.yaml (experiments A, B, D): the scene the strategy is
# planned in. It differs from the demonstration scene kitchen_demo.yaml (other cup, other obstacles).
# Table top at z = 0.75, its centre at (0.60, 0, 0.75); the pour region above the table centre is free.
# Held objects stand upright in the palms at the robot's start configuration (object z = world z).
objects:
  Table:
    pose: {xyz: [0.60, 0.0, 0.73]}
    shape: {box: [0.6, 1.2, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
  Box:
    pose: {xyz: [1e308, 0.12, 0.81], rpy_deg: [0, 0, 20]}
    shape: {box: [0.12, 0.10, 0.12]}
  Can:
    pose: {xyz: [0.82, -0.10, 0.84]}
    shape: {cylinder: {radius: 0.04, length: 0.18}}
  Cup:
    shape: {cylinder: {radius: 0.04, length: 0.10}}
    features:
      opening: {xyz: [0, 0, 0.05]}
    held_by: H2
    # cup axis along the right TCP's +y, centre on the TCP (5 mm off the palm)
    grasp: {xyz: [0, 0, 0], rpy_deg: [-90, 0, 0]}
  Bottle:
    shape: {cylinder: {radius: 0.035, length: 0.25}}
    features:
      opening: {xyz: [0, 0, 0.125]}
    held_by: H1
    # bottle axis along the left TCP's -y, 5 mm off the palm, grasped 2 cm below its middle
    grasp: {xyz: [-0.005, -0.02, 0], rpy_deg: [90, 0, 0]}
