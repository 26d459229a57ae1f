# Second robot of the paper (experiment C): a 6-DOF arm (Staubli TX90 kinematics) with a wrist
# force-torque sensor and a three-finger 4-DOF hand in the manner of the BarrettHand BH8 (see the
# comment at the top of the URDF for sources and conventions).
# G1: the 4 actuated hand joints. Coupled <mimic> joints, not listed: bh_spread_f2 (F2 spread, 1:1),
# bh_f1_dist, bh_f2_dist, bh_f3_dist (1/3 of the finger's inner joint).
name: arm6_ft_hand
urdf: arm6_ft_hand.urdf
manipulators:
  H1: {base: base_link, tip: tcp}
  # the fingertips: centre of the distal link's tip sphere (radius 0.009, 0.041 m along the link)
  Tip1: {base: base_link, tip: bh_f1_distal, tcp: {xyz: [0.041, 0, 0]}}
  Tip2: {base: base_link, tip: bh_f2_distal, tcp: {xyz: [0.041, 0, 0]}}
  Tip3: {base: base_link, tip: bh_f3_distal, tcp: {xyz: [0.041, 0, 0]}}
hands:
  G1: {joints: [bh_spread, bh_f1_prox, bh_f2_prox, bh_f3_prox]}
sensors:
  F1: {type: force_torque, link: ft_frame}
# Start: hand pointing straight down (TCP z = -z_world), TCP at (0.653, 0.05, 0.998), 0.25 m above the
# table top and above the block of data/scenes/table_grasp.yaml; fingers pre-shaped (inner joints 50 deg,
# F1/F2 opposite F3 across the block's 5 cm width).
start_deg:
  H1: [0, 25, 70, 0, 85, 75]
  G1: [0, 50, 50, 50]
collision:
  # touching by construction: the hand sits on the sensor; the inner finger links start on the palm plate
  disabled_pairs:
    - [ft_sensor, bh_base]
    - [bh_base, bh_f1_proximal]
    - [bh_base, bh_f2_proximal]
    - [bh_base, bh_f3_proximal]
