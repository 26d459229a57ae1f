# an infinite angle made every rotation NaN
objects:
  Table:
    pose: {xyz: [0.6, 0, 0.73], rpy_deg: [0, .inf, 0]}
    shape: {box: [0.6, 1.2, 0.04]}
