# `stratagem learn far_feature.csv --true-keyframes` spent minutes in region fitting: every value
# in the frame of Cup.opening was NaN (Welzl's minimum enclosing circle without end)
scene:
  objects:
    Cup:
      pose: {xyz: [0.5, 0, 0.8]}
      shape: {cylinder: {radius: 0.04, length: 0.1}}
      features:
        opening: {xyz: [0, 0, 1e308]}
keyframes: [0, 0.02]
