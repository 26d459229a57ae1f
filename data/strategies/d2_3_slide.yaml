# Slide a held object on the table top, orientation free (paper, experiment D2.3), with the
# bimanual robot in the kitchen scene. The same task as D2.1 (data/strategies/d2_1_slide.yaml:
# same start, nodes, regions and durations, so the rows compare) without any orientation
# constraint. The Cup, held upright by H2, starts 13 cm above the table top (its bottom at
# z 0.88, the top at z 0.75). Three arcs, only H2 moving:
#   1. start -> down: bring the Cup down to the table, its centre 7-9 cm above Table.top (its
#      bottom 2-4 cm above the top while upright), within 3 cm of its start position in x, y;
#   2. down -> via: slide it inwards and forwards, its centre kept 7-9 cm above the top over
#      the table, to pass the point via (a 3 x 3 x 2 cm box around (0.66, -0.13) on the table);
#   3. via -> end: slide on to the target (a 4 x 4 x 2 cm box around (0.56, -0.04)).
# The Cup may turn and tilt freely: only its centre is constrained (a tilted Cup, radius 4 cm
# and 10 cm long, reaches at most 6.4 cm below its centre, so it cannot touch the top at 7 cm;
# the hand and the arm must still stay clear of the Table, the Box and the Can, which stands at
# (0.82, -0.10)). The paper's row fails in 67 % of its runs because its projections onto the
# constraint manifold are seldom collision free; the strategy is the same here, the planner's
# projection and sampling are ours.
# Regions are in the Table.top frame (centre of the top face, axes as the world's) unless
# written in the world frame. Units: metres, seconds, degrees.
strategy: d2_3_slide
robot: ../robots/bimanual_lwr.yaml
scene: ../scenes/kitchen.yaml
nodes:
  - id: start
  - id: down
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.01, -0.265, 0.07], max: [0.05, -0.205, 0.09]}}
  - id: via
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [0.045, -0.145, 0.07], max: [0.075, -0.115, 0.09]}}
  - id: end
    time: [0, 40]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.06, -0.06, 0.07], max: [-0.02, -0.02, 0.09]}}
arcs:
  - from: start                     # down to the table, orientation free
    to: down
    duration: [0.5, 10]
    moving: [H2]
  - from: down                      # slide to the point via, just above the top
    to: via
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.25, -0.55, 0.07], max: [0.25, 0.55, 0.09]}}
  - from: via                       # slide on to the target, just above the top
    to: end
    duration: [0.5, 10]
    moving: [H2]
    constraints:
      - {object: Cup, quantity: position,
         region: {type: box, frame: Table.top, min: [-0.25, -0.55, 0.07], max: [0.25, 0.55, 0.09]}}
