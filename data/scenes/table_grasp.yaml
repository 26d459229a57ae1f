# Force-grasp scene for data/robots/arm6_ft_hand.yaml (experiment C): a block standing on a table, right
# below the hand's start position, 5 cm wide across the grasp and 12 cm tall (so that the fingers, closed
# on its faces with the palm on its top, stay above the table). It stands until the strategy grasps it.
# Table top at z = 0.75, block top at z = 0.87.
objects:
  Table:
    pose: {xyz: [0.70, 0.0, 0.73]}
    shape: {box: [0.6, 1.0, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
  Block:
    pose: {xyz: [0.653, 0.05, 0.81], rpy_deg: [0, 0, 15]}
    shape: {box: [0.08, 0.05, 0.12]}
    features:
      top: {xyz: [0, 0, 0.06]}
      # grasp axes on the top face: z down (the approach), x along the block's 5 cm width (its y);
      # a hand TCP in this orientation has F3 and F1/F2 on either side of that width
      grip: {xyz: [0, 0, 0.06], rpy_deg: [180, 0, 90]}
