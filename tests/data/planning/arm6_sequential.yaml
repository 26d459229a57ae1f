# Planner test (6-DOF arm with hand, table_grasp scene): a short sequential approach. The TCP
# (H1) starts pointing straight down 0.198 m above the Block's top face, right above its centre.
#   1. start -> above: H1 descends 10-13 cm, into a box 7-10 cm above Block.top (within
#      1 cm of its centre, the box in the Block.top frame), pointing down: TCP z within 10
#      degrees of world -z, written as a cone about the z axis of a region frame turned by
#      rpy_deg [180, 0, 0] (its z points down). The fingertips reach about 4.3 cm below the TCP,
#      so even at the lowest they stay about 2 cm above the Block;
#   2. above -> shaped: only the hand G1 moves, closing its fingers from 50 to 60-80 degrees
#      (joints box, spread within 0-10 degrees);
#   3. shaped -> end: H1 lifts back up, 20-30 cm above Block.top, pointing down (the same
#      condition written in the world frame: TCP z at 165-180 degrees from +z).
# Units: metres, seconds, degrees.
strategy: arm6_sequential
robot: ../../../data/robots/arm6_ft_hand.yaml
scene: ../../../data/scenes/table_grasp.yaml
nodes:
  - id: start
  - id: above
    constraints:
      - {object: H1, quantity: position,
         region: {type: box, frame: Block.top, min: [-0.01, -0.01, 0.07], max: [0.01, 0.01, 0.10]}}
      - {object: H1, quantity: axis_z,
         region: {type: cone, frame: world, offset: {rpy_deg: [180, 0, 0]}, half_angle_deg: [0, 10]}}
  - id: shaped
    constraints:
      - {object: G1, quantity: joints,
         region: {type: box, min_deg: [0, 60, 60, 60], max_deg: [10, 80, 80, 80]}}
  - id: end
    time: [0, 30]
    constraints:
      - {object: H1, quantity: position,
         region: {type: box, frame: Block.top, min: [-0.03, -0.03, 0.20], max: [0.03, 0.03, 0.30]}}
arcs:
  - from: start                     # descend, pointing down
    to: above
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: H1, quantity: axis_z,
         region: {type: cone, frame: world, offset: {rpy_deg: [180, 0, 0]}, half_angle_deg: [0, 10]}}
  - from: above                     # pre-shape the hand, the arm still
    to: shaped
    duration: [0.5, 5]
    moving: [G1]
  - from: shaped                    # lift, pointing down
    to: end
    duration: [0.5, 10]
    moving: [H1]
    constraints:
      - {object: H1, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [165, 180]}}
