# Post-processing test (time parameterisation): post_hold.yaml with a bound on the Bottle's speed
# on the first arc (at most 1 m/s): re-timed when the timed path keeps it, else the tick timing.
# Units: metres, seconds, degrees.
strategy: post_velocity
robot: ../../../data/robots/bimanual_lwr.yaml
scene: ../../../data/scenes/kitchen.yaml
nodes:
  - id: start
  - id: lifted
  - id: end
arcs:
  - from: start
    to: lifted
    duration: [2, 10]
    moving: [H1]
    constraints:
      - {object: Bottle, quantity: velocity, region: {type: sphere, frame: world, radius: [0, 1]}}
  - from: lifted
    to: end
    duration: [0.2, 10]
    moving: [H1]
