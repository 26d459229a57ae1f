# Experiment C (paper, sections V.A and VIII.C, fig. 2): grasping an object using force values, on
# the second robot (data/robots/arm6_ft_hand.yaml): a 6-DOF arm with TCP H1, a wrist force-torque
# sensor F1 and a three-finger hand G1 (spread, then the inner joints of F1, F2, F3) whose fingertips
# are the manipulators Tip1-Tip3 (centres of the 9 mm fingertip spheres). Scene:
# data/scenes/table_grasp.yaml, a block 5 cm wide and 12 cm tall standing on a table below the start.
#
# What it models: the hand goes above the block, pointing down, with F3 and F1/F2 on either side of
# the block's 5 cm width (H1's orientation within 2 deg of the frame Block.grip); descends straight
# down (TCP in a 4 mm cylinder about the block's vertical axis) until the palm's finger knuckles press
# on the block's top; closes the fingers until their tips press on the block's faces, the spread
# kept and the fingertips above the table top; grasps the block; lifts it at least 10 cm, upright,
# fingers held closed. The two conditional arcs are the branch at descend_done: a reaction force of
# more than 5 N (world z) goes on to grasp (priority 1); otherwise back above the object to descend
# again (priority 0; our reading of fig. 2). Conditional arcs are only taken during execution: the
# planner plans the nominal path descend_done -> grasp through the settle arc.
#
# Contacts stand for forces: the planner and the validator have no force model, so the touch that
# makes the wrist force exceed the threshold is an allowed contact that ends the descent 1-4 mm deep
# in the block's top (the knuckles' faces lie 39 mm behind the TCP), and the squeeze is the fingertip
# spheres 0-4 mm deep in its faces. The force condition itself is evaluated at execution only.
# Units here: metres, seconds, degrees, newtons (the paper's figures use mm and ms).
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
  - id: descend_done                # the knuckles pressed on the block's top: the contact force
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [-0.043, -0.040]}}
  - id: grasp
  - id: grasped                     # the fingertips pressed on the block's faces, F3 opposite F1/F2
    constraints:
      - {object: Tip1, quantity: position,
         region: {type: box, frame: Block.grip, min: [0.030, -0.04, 0.0], max: [0.034, 0.04, 0.12]}}
      - {object: Tip2, quantity: position,
         region: {type: box, frame: Block.grip, min: [0.030, -0.04, 0.0], max: [0.034, 0.04, 0.12]}}
      - {object: Tip3, quantity: position,
         region: {type: box, frame: Block.grip, min: [-0.034, -0.04, 0.0], max: [-0.030, 0.04, 0.12]}}
    attach: [{object: Block, to: H1}]
  - id: end                         # the block lifted at least 10 cm off the table
    time: [0, 40]
    constraints:
      - {object: Block, quantity: position,
         region: {type: box, frame: Table.top, min: [-.inf, -.inf, 0.16], max: [.inf, .inf, 0.40]}}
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
         region: {type: cylinder, frame: Block.top, radius: [0, 0.004], z: [-0.043, 0.25]}}
      - {object: H1, quantity: orientation,
         region: {type: box, frame: Block.grip, min_deg: [-2, -2, -2], max_deg: [2, 2, 2]}}
    allowed_contacts: [[H1, Block]]
    contact_depth: 0.006
  - from: descend_done              # settle: nothing moves
    to: grasp
    duration: [0, 0.5]
    moving: []
    allowed_contacts: [[H1, Block]]
    contact_depth: 0.006
  - from: grasp                     # close the fingers onto the faces, fingertips above the table top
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
    allowed_contacts: [[H1, Block]]
    contact_depth: 0.006
  - from: grasped                   # lift, fingers closed, the block upright
    to: end
    duration: [0.5, 5]
    moving: [H1]
    constraints:
      - {object: Block, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 10]}}
    allowed_contacts: [[Block, Table]]   # it stands on the table when the lift begins
    contact_depth: 0.001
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
