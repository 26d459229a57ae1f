# The experiments of the paper's section VIII as a benchmark suite (`stratagem bench`): each a
# strategy planned on its own robot and scene, the planners that run it, and the paper's
# Table II figures (Core 2 Duo 2.4 GHz, 20 s budget; median planning time in seconds and the
# success rate). `tdcsp` is the paper's TDCSP-RRT column, compared with our tdcsp-birrt and
# tdcsp-rrt; `rrt` is its plain RRT column, compared with our birrt (the same search without
# the constraints, each path given the full check). time_above_s: the paper gives "> that".
# ompl-projected (OMPL's ProjectedStateSpace + RRTConnect) runs where every segment of the
# linearised strategy is a single arc. PP (pick and place) is ours: the paper has no such row.
# Paths are relative to this file.
experiments:
  - id: A
    title: pour-in
    strategy: strategies/pour_in.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, ompl-projected]
    paper: {tdcsp: {time_s: 5.3, success: 0.90}}
  - id: B
    title: powerful pouring
    strategy: strategies/powerful_pouring.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, ompl-projected]
    paper: {tdcsp: {time_s: 6.2, success: 0.98}}
  - id: C
    title: force grasp
    strategy: strategies/force_grasp.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, birrt]
    paper: {tdcsp: {time_s: 2.7, success: 1.00}}
  - id: PP
    title: pick and place (not in the paper)
    strategy: strategies/pick_place.yaml
    planners: [tdcsp-birrt, tdcsp-rrt]
  - id: D1
    title: two arms, switch time found
    strategy: strategies/d1_parallel.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, birrt]
    paper: {tdcsp: {time_s: 3.7, success: 0.95}, rrt: {time_s: 5.8, success: 0.81}}
  - id: D2.1
    title: slide, orientation fixed
    strategy: strategies/d2_1_slide.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, birrt, ompl-projected]
    paper: {tdcsp: {time_s: 1.12, success: 0.99}, rrt: {time_above_s: 20, success: 0}}
  - id: D2.2
    title: slide, free about z
    strategy: strategies/d2_2_slide.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, birrt, ompl-projected]
    paper: {tdcsp: {time_s: 3.0, success: 0.98}, rrt: {time_above_s: 20}}
  - id: D2.3
    title: slide, orientation free
    strategy: strategies/d2_3_slide.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, birrt, ompl-projected]
    paper: {tdcsp: {time_s: 9.8, success: 0.33}, rrt: {time_above_s: 20}}
  - id: D3
    title: along an axis, through an area
    strategy: strategies/d3_axis.yaml
    planners: [tdcsp-birrt, tdcsp-rrt, birrt, ompl-projected]
    paper: {tdcsp: {time_s: 2.2, success: 1.00}, rrt: {time_above_s: 20}}
