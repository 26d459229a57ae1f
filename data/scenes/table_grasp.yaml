# Force-grasp scene for data/robots/arm6_ft_hand.yaml (experiment C): a small block lying on a table
# (not held: a fixed obstacle, since the planner has no contact model), right below the hand's start
# position. Table top at z = 0.75, block top at z = 0.80.
objects:
  Table:
    pose: {xyz: [0.70, 0.0, 0.73]}
    shape: {box: [0.6, 1.0, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
  Block:
    pose: {xyz: [0.653, 0.05, 0.775], rpy_deg: [0, 0, 15]}
    shape: {box: [0.08, 0.05, 0.05]}
    features:
      top: {xyz: [0, 0, 0.025]}
      # grasp axes on the top face: z down (the approach), x along the block's 5 cm width (its y);
      # a hand TCP in this orientation has F3 and F1/F2 on either side of that width
      grip: {xyz: [0, 0, 0.025], rpy_deg: [180, 0, 90]}
