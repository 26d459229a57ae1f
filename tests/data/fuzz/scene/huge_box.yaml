# fuzz finding: a box of 1e300 m passed as "positive and finite"; FCL's bounding volumes overflow
objects:
  Wall:
    shape: {box: [1e300, 1, 1]}
