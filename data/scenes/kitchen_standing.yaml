# One-arm pour-in scene for data/robots/bimanual_lwr.yaml (data/strategies/pour_standing.yaml): the
# scene the strategy is planned in. The cup stands on the table, not held; the bottle is in the left
# hand (H1) as in kitchen.yaml. Table top at z = 0.75. The demonstration scene is
# kitchen_standing_demo.yaml (other cup, other obstacles).
objects:
  Table:
    pose: {xyz: [0.60, 0.0, 0.73]}
    shape: {box: [0.6, 1.2, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
  Box:
    pose: {xyz: [0.82, 0.20, 0.81], rpy_deg: [0, 0, 20]}
    shape: {box: [0.12, 0.10, 0.12]}
  Can:
    pose: {xyz: [0.84, -0.12, 0.84]}
    shape: {cylinder: {radius: 0.04, length: 0.18}}
  Cup:
    pose: {xyz: [0.50, 0.05, 0.80]}
    shape: {cylinder: {radius: 0.04, length: 0.10}}
    features:
      opening: {xyz: [0, 0, 0.05]}
  Bottle:
    shape: {cylinder: {radius: 0.035, length: 0.25}}
    features:
      opening: {xyz: [0, 0, 0.125]}
    held_by: H1
    # bottle axis along the left TCP's -y, 5 mm off the palm, grasped 2 cm below its middle
    grasp: {xyz: [-0.005, -0.02, 0], rpy_deg: [90, 0, 0]}
