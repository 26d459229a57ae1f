# a feature beyond the workspace bound (the learn hang of the issue, in a scene of its own)
objects:
  Table:
    pose: {xyz: [0.6, 0, 0.73]}
    shape: {box: [0.6, 1.2, 0.04]}
    features:
      top: {xyz: [0, 0, 1e308]}
