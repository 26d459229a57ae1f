scene:
  objects:
    Table:
      pose: {xyz: [0.6, 0, 0.73]}
      shape: {box: [0.6, 1.2, 0.04]}
      features:
        top: {xyz: [0, 0, 0.02]}
    Vase:
      pose: {xyz: [0.7901963505233015, -0.029965423701087637, 0.875], rpy_deg: [0, -0, -6.937068317399984]}
      shape: {cylinder: {radius: 0.05, length: 0.25}}
    Book:
      pose: {xyz: [0.48487510393937344, -0.0370646741135575, 0.77], rpy_deg: [0, -0, 6.623613319618847]}
      shape: {box: [0.2, 0.14, 0.04]}
    Cup:
      shape: {cylinder: {radius: 0.045, length: 0.09}}
      features:
        opening: {xyz: [0, 0, 0.045]}
      held_by: H2
      grasp: {xyz: [0.005, 0, 0], rpy_deg: [-89.99999999999999, 0, 0]}
    Bottle:
      shape: {cylinder: {radius: 0.035, length: 0.25}}
      features:
        opening: {xyz: [0, 0, 0.125]}
      held_by: H1
      grasp: {xyz: [-0.005, -0.02, 0], rpy_deg: [89.99999999999999, -0, 0]}
  start_deg:
    G2: [0, 0, 0, 0, 0, 40, 45, 0, 40, 45, 0, 40, 45]
