# Experiment C (paper, sections V.A and VIII.C, fig. 2): grasping a small object using force values,
# on the second robot (data/robots/arm6_ft_hand.yaml): a 6-DOF arm with TCP H1, a wrist
# force-torque sensor F1 and a three-finger hand G1 (spread, then the inner joints of F1, F2, F3)
# whose fingertips are the manipulators Tip1-Tip3 (centres of the 9 mm fingertip spheres). Scene:
# data/scenes/table_grasp.yaml, an 8 x 5 x 5 cm block on a table, right below the start.
#
# What it models: the hand goes above the block, pointing down, with F3 and F1/F2 on either side
# of the block's 5 cm width (H1's orientation within 2 deg of the frame Block.grip); descends
# straight down (TCP in a 4 mm cylinder about the block's vertical axis) until the wrist force
# exceeds a threshold; closes the fingers, spread kept, while the fingertips keep their distance
# to the table top; lifts the hand straight up, fingers held closed. The two conditional arcs are
# the branch at descend_done: a reaction force of more than 5 N (world z) goes on to grasp
# (priority 1); otherwise back above the object to descend again (priority 0; our reading of
# fig. 2).
# Conditional arcs are only taken during execution: the planner plans the nominal path
# descend_done -> grasp through the settle arc.
#
# Where it departs from the paper (the planner and the validator have no contact model, so any
# touch between the robot and the block or the table is a collision):
# - The descent stops in a fixed height window (TCP 15-25 mm above the block top, the fingertip
#   spheres 1-2 cm above the table top, beside the block's faces), standing for the height at
#   which the force threshold would be reached; the force condition is only evaluated at execution.
# - The fingers do not squeeze the block: they end at 64-70 deg, short of contact (the fingertips
#   about 0.5-2 cm from its faces). The closing is not a fixed precalculated motion (the paper's
#   "Grasp" sub-strategy): on the way the fingers may move anywhere collision-free within their
#   limits (so also closer to the block), the spread held at 0 and the fingertips above the table.
# - The Block stays a fixed obstacle of the scene, not held: the lift is the hand's (TCP at least
#   10 cm above its highest grasp height, in the Block.top frame); the block stays on the table.
# - Units here: metres, seconds, degrees, newtons (the paper's figures use mm and ms).
strategy: force_grasp
robot: ../robots/arm6_ft_hand.yaml
scene: ../scenes/table_grasp.yaml
nodes:
  - id: start
  - id: above_object
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [0.10, 0.25]}}
      - {object: H1, quantity: orientation,
         region: {type: box, frame: Block.grip, min_deg: [-2, -2, -2], max_deg: [2, 2, 2]}}
  - id: descend_done                # the expected contact height
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [0.015, 0.025]}}
  - id: grasp
  - id: grasped                     # fingers closed near the block's faces, spread unchanged
    constraints:
      - {object: G1, quantity: joints,
         region: {type: box, min_deg: [0, 64, 64, 64], max_deg: [0, 70, 70, 70]}}
  - id: end                         # the hand lifted at least 10 cm above its grasp height
    time: [0, 40]
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [0.125, 0.30]}}
arcs:
  - from: start                     # move above the object, hand open
    to: above_object
    duration: [1, 10]
    moving: [H1]
  - from: above_object              # descend straight down, keeping the grasp orientation
    to: descend_done
    duration: [0.5, 5]
    moving: [H1]
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [0.015, 0.25]}}
      - {object: H1, quantity: orientation,
         region: {type: box, frame: Block.grip, min_deg: [-2, -2, -2], max_deg: [2, 2, 2]}}
  - from: descend_done              # settle: nothing moves
    to: grasp
    duration: [0, 0.5]
    moving: []
  - from: grasp                     # close the fingers, fingertips above the table top
    to: grasped
    duration: [0.5, 5]
    moving: [G1]
    constraints:
      - {object: G1, quantity: joints,     # the spread kept (the fingers stay opposite)
         region: {type: box, min_deg: [0, 0, 0, 0], max_deg: [0, 140, 140, 140]}}
      - {object: Tip1, quantity: position,   # tip sphere at least 3 mm above the table top
         region: {type: box, frame: Table.top, min: [-.inf, -.inf, 0.012], max: [.inf, .inf, .inf]}}
      - {object: Tip2, quantity: position,
         region: {type: box, frame: Table.top, min: [-.inf, -.inf, 0.012], max: [.inf, .inf, .inf]}}
      - {object: Tip3, quantity: position,
         region: {type: box, frame: Table.top, min: [-.inf, -.inf, 0.012], max: [.inf, .inf, .inf]}}
  - from: grasped                   # lift straight up, fingers closed, the hand still pointing down
    to: end
    duration: [0.5, 5]
    moving: [H1]
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [0.015, 0.30]}}
      - {object: H1, quantity: orientation,
         region: {type: box, frame: Block.grip, min_deg: [-2, -2, -2], max_deg: [2, 2, 2]}}
conditional_arcs:
  - from: descend_done              # contact: a reaction force of more than 5 N, upwards
    to: grasp
    priority: 1
    condition:
      - {object: F1, quantity: force,
         region: {type: box, frame: world, min: [-.inf, -.inf, 5], max: [.inf, .inf, .inf]}}
  - from: descend_done              # no contact yet: back above the object, descend again
    to: above_object
    priority: 0
    condition:
      - {object: F1, quantity: force,
         region: {type: box, frame: world, min: [-.inf, -.inf, -.inf], max: [.inf, .inf, 5]}}
