# Through-event timing test (time parameterisation; bimanual robot, kitchen scene): H1 moves
# the Bottle out in a straight line (two joints at once; the test's hand-made path) to the 6 mm
# box of node `lifted` (the test centres it on the path's tick 200; the box here is
# post_hold.yaml's), and on in the same line for 20 ticks. The way on must last at most
# 0.25 s: too short to start it from rest (0.1 rad at 4 rad/s^2 takes 0.32 s rest to rest), so
# the timing passes through `lifted` at speed. Units: metres, seconds.
strategy: post_through
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: lifted
    constraints:
      - {object: Bottle, quantity: position,
         region: {type: box, frame: world, min: [0.4785, 0.6154, 0.8929], max: [0.4845, 0.6214, 0.8989]}}
  - id: end
    time: [0, 30]
arcs:
  - from: start                     # out
    to: lifted
    duration: [0.5, 10]
    moving: [H1]
  - from: lifted                    # on, fast
    to: end
    duration: [0.1, 0.25]
    moving: [H1]
