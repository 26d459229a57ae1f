# A low table in front of the WAM, with a marker to reach above.
objects:
  Table:
    pose: {xyz: [0.7, 0.0, -0.35]}
    shape: {box: [0.6, 0.8, 0.04]}
    features:
      top: {xyz: [0, 0, 0.02]}
  Marker:
    pose: {xyz: [0.6, 0.1, -0.31]}
    shape: {cylinder: {radius: 0.03, length: 0.04}}
