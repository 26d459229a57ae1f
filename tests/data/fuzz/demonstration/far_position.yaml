# a recorded position beyond the workspace bound (row 3, Cup.z)
scene:
  objects:
    Cup:
      shape: {cylinder: {radius: 0.04, length: 0.1}}
