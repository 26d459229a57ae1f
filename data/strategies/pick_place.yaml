# One-hand pick and place on the bimanual robot (data/robots/bimanual_lwr.yaml) in the scene
# data/scenes/table_pick.yaml: the right hand (arm H2, hand G2) picks a cup that stands free on the
# table, carries it upright over a box and puts it down on a target area beyond the box, lets go and
# moves away. The left arm and hand (H1, G1) are held still throughout: every arc moves only H2
# and/or G2.
#
# What it models, arc by arc:
#   1. open the fingers and bring the open hand above the cup, beside its axis: the cup's axis along
#      the TCP's y (the finger-spread axis, up), the palm facing the cup, the fingers pointing forward;
#   2. lower the hand straight down beside the cup until the TCP is 1-2 cm above the cup's centre
#      (the palm and the ring finger then clear the table top), the cup's axis through the TCP and
#      the palm about 6 mm off the cup's surface all the way (the open fingers lie along the palm);
#   3. close index, middle and ring finger until they touch the cup (the thumb stays in the palm
#      plane): the grasp, after which the cup moves with H2;
#   4. lift the cup straight up, at least 12 cm (its bottom 2 cm above the box's top);
#   5. carry it over the box, its bottom kept above the box's top;
#   6. carry it above the target area, its bottom still above the box's top;
#   7. put it down straight, its bottom on the table top: the release, after which the cup stands
#      there;
#   8. open the fingers;
#   9. raise the open hand straight up beside the cup (the reverse of 2) until it is above the cup.
# The cup is held upright (its axis within 10 deg of world z) from the lift to the put-down, and the
# fingers point forward (within 45 deg of world +x) from the descent to the end, so that the open
# fingers, 17 cm long, cannot swing into the box at the target. The hand comes from above and leaves
# upwards, and the cup is carried at a height that clears the box, so that no motion passes close by
# the box's edges (the right hand starts above the box): paths shortened by the planner run along
# obstacles and may then graze them between its collision checks.
#
# Grasp and release are attach/detach; contacts stand for the forces the planner does not model.
# The fingers touch the cup when they close on it, stay so while it is carried, and touch it again
# when they begin to open (up to 6 mm deep); the cup stands on the table when the lift begins and
# when the put-down ends (up to 1 and 2 mm). The joint box of `grasped` was found with `stratagem
# robot check` and a planar model of the fingers, for the at_cup poses this file allows: its
# configurations lie between about 1 mm short of the cup's surface and 6 mm into it.
# G2's joints, in order: thumb base, abd, prox, med; index abd, prox, med; middle abd, prox, med;
# ring abd, prox, med.
# Units: metres, seconds, degrees.
strategy: pick_place
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/table_pick.yaml
nodes:
  - id: start
  - id: above_cup                   # open hand 13-16 cm above the grasp, above the box's top
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: H2, min: [0.001, -0.16, -0.0015], max: [0.003, -0.13, 0.0015]}}
      - {object: H2, quantity: axis_y, region: {type: cone, frame: Cup, half_angle_deg: [0, 2]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 30 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 30]}}
      - {object: G2, quantity: joints,         # fingers open (straight), thumb in the palm plane
         region: {type: box, min_deg: [0, -5, 0, 0, -5, 0, 0, -5, 0, 0, -5, 0, 0],
                             max_deg: [5, 5, 5, 5, 5, 10, 10, 5, 10, 10, 5, 10, 10]}}
  - id: at_cup                      # cup axis through the TCP, the TCP 1-2 cm above the cup's centre
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: H2, min: [0.001, -0.020, -0.0015], max: [0.003, -0.010, 0.0015]}}
  - id: grasped                     # index, middle, ring closed onto the cup
    constraints:
      - {object: G2, quantity: joints,
         region: {type: box, min_deg: [0, -5, 0, 0, -5, 47, 55, -5, 47, 55, -5, 47, 55],
                             max_deg: [5, 5, 5, 5, 5, 49, 56, 5, 49, 56, 5, 49, 56]}}
    attach: [{object: Cup, to: H2}]
  - id: lifted                      # cup 12-20 cm above where it stood
    constraints:
      - {object: Cup, quantity: position,
         region: {type: cylinder, frame: Table.cup_spot, radius: [0, 0.02], z: [0.17, 0.25]}}
  - id: via                         # cup over the box, its bottom 2-10 cm above the box's top
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Box.top, min: [-0.04, -0.02, 0.07], max: [0.04, 0.02, 0.15]}}
  - id: above_target                # cup above the target area, nearly upright
    constraints:
      - {object: Cup, quantity: position,
         region: {type: cylinder, frame: Table.target, radius: [0, 0.01], z: [0.17, 0.25]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
  - id: placed                      # cup bottom 0-2 mm above the table top, within 1 cm of the target
    constraints:
      - {object: Cup, quantity: position,
         region: {type: cylinder, frame: Table.target, radius: [0, 0.01], z: [0.050, 0.052]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 2]}}
    detach: [Cup]
  - id: released                    # fingers open again
    constraints:
      - {object: G2, quantity: joints,
         region: {type: box, min_deg: [0, -5, 0, 0, -5, 0, 0, -5, 0, 0, -5, 0, 0],
                             max_deg: [5, 5, 5, 5, 5, 10, 10, 5, 10, 10, 5, 10, 10]}}
  - id: end                         # open hand 13-16 cm above the grasp, above the cup's top
    time: [0, 60]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: H2, min: [0.0, -0.16, -0.003], max: [0.004, -0.13, 0.003]}}
arcs:
  - from: start                     # 1. above the cup, opening the fingers
    to: above_cup
    duration: [0.5, 10]
    moving: [H2, G2]
  - from: above_cup                 # 2. straight down beside the cup, fingers open
    to: at_cup
    duration: [0.5, 5]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: H2, min: [0.001, -0.16, -0.0015], max: [0.003, -0.010, 0.0015]}}
      - {object: H2, quantity: axis_y, region: {type: cone, frame: Cup, half_angle_deg: [0, 2]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 45 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 45]}}
  - from: at_cup                    # 3. close the fingers until they touch the cup
    to: grasped
    duration: [0.5, 3]
    moving: [G2]
    allowed_contacts: [[G2, Cup]]
    contact_depth: 0.006
  - from: grasped                   # 4. lift straight up, upright
    to: lifted
    duration: [0.5, 5]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: cylinder, frame: Table.cup_spot, radius: [0, 0.02], z: [0.049, 0.25]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 10]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 45 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 45]}}
    allowed_contacts: [[Cup, Table]]   # it stands on the table when the lift begins
    contact_depth: 0.001
  - from: lifted                    # 5. over the box, upright, its bottom above the box's top
    to: via
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-.inf, -.inf, 0.17], max: [.inf, .inf, 0.35]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 10]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 45 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 45]}}
  - from: via                       # 6. above the target area, upright, its bottom above the box's top
    to: above_target
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-.inf, -.inf, 0.17], max: [.inf, .inf, 0.35]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 10]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 45 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 45]}}
  - from: above_target              # 7. straight down onto the table top, nearly upright
    to: placed
    duration: [0.5, 5]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: cylinder, frame: Table.target, radius: [0, 0.01], z: [0.050, 0.25]}}
      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, half_angle_deg: [0, 5]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 45 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 45]}}
    allowed_contacts: [[Cup, Table]]   # it stands on the table when the put-down ends
    contact_depth: 0.002
  - from: placed                    # 8. open the fingers, which touch the cup at first
    to: released
    duration: [0.5, 3]
    moving: [G2]
    allowed_contacts: [[G2, Cup]]
    contact_depth: 0.006
  - from: released                  # 9. straight up beside the cup, fingers open
    to: end
    duration: [0.5, 5]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: H2, min: [0.0, -0.16, -0.003], max: [0.004, -0.005, 0.003]}}
      - {object: H2, quantity: axis_y, region: {type: cone, frame: Cup, half_angle_deg: [0, 3]}}
      - {object: H2, quantity: axis_z,         # fingers forward: within 45 deg of world +x
         region: {type: cone, frame: world, offset: {rpy_deg: [0, 90, 0]}, half_angle_deg: [0, 45]}}
