"""stratagem: strategy graphs from demonstrations, and plans that satisfy them.

Load a strategy, plan it on its robot in its scene, check the result independently, learn
strategies from demonstrations and make synthetic ones::

    import stratagem
    strategy = stratagem.Strategy.load(stratagem.data_dir() / "strategies/pour_in.yaml")
    plan = stratagem.plan(strategy, seed=1, budget=10)
    print(plan.status, plan.q.shape, plan.node_times)
    assert stratagem.check(strategy, plan).valid
    plan.save("pour_in.trajectory.json")
    stratagem.view(strategy, plan, "pour_in.html")  # a page: robot, regions, graph, margins

Bad input raises InputError (with file, line, column, key and value); a bad argument raises
ValueError or TypeError. Ctrl-C (KeyboardInterrupt) stops a plan or demo_gen at once.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Union

from . import _stratagem
from ._stratagem import (Demonstration, Execution, InputError, Plan, Report, Robot, Scene,
                         Strategy)

__all__ = [
    "Demonstration", "Execution", "InputError", "Learned", "Plan", "Report", "Robot", "Scene",
    "Strategy", "check", "data_dir", "demo_gen", "execute", "learn", "plan", "view",
]

PathLike = Union[str, "os.PathLike[str]"]


def _strategy_from_dict(spec: Dict[str, Any], folder: Optional[PathLike] = None) -> Strategy:
    """A strategy from a dict with the strategy file's keys (FORMATS.md "Strategy").

    Robot, scene and sub-strategy paths resolve against `folder` (default: the current
    folder). Raises InputError as loading the file would, naming "<dict>" and the line of the
    value in the dict's JSON text (one key per line).
    """
    if not isinstance(spec, dict):
        raise TypeError("Strategy.from_dict needs a dict, not " + type(spec).__name__)
    text = json.dumps(spec, indent=1)
    base = Path(folder) if folder is not None else Path.cwd()
    return Strategy.from_text(text, base / "<dict>")


Strategy.from_dict = staticmethod(_strategy_from_dict)


def data_dir() -> Path:
    """The shipped data folder: robots/, scenes/, strategies/, models/, experiments.yaml."""
    return Path(_stratagem.data_dir())


def plan(strategy: Union[Strategy, PathLike], robot: Union[Robot, PathLike, None] = None,
         scene: Union[Scene, PathLike, None] = None, planner: str = "tdcsp-birrt", seed: int = 1,
         budget: float = 20.0, shortcut: bool = True, retime: bool = True,
         acceleration: float = 4.0, package_paths: Sequence[PathLike] = (),
         **parameters: Any) -> Plan:
    """Plans a strategy, then shortens and times the path, as `stratagem plan` does.

    robot and scene default to the strategy's own files. parameters are the planner's
    (tick_seconds, velocity_scale, max_step, constrained_sample_probability,
    goal_sample_probability, max_extend_steps, projector, collision_substeps,
    goal_test_node_cap). The GIL is released while planning; KeyboardInterrupt cancels it.
    Same seed, same plan (the CLI's too). An unsolved plan is returned, not raised: look at
    plan.solved, plan.status and plan.message.
    """
    return _stratagem.plan(strategy, robot, scene, planner, seed, budget, shortcut, retime,
                           acceleration, [Path(p) for p in package_paths], **parameters)


def check(strategy: Union[Strategy, PathLike], trajectory: Union[Plan, PathLike],
          robot: Union[Robot, PathLike, None] = None, scene: Union[Scene, PathLike, None] = None,
          package_paths: Sequence[PathLike] = ()) -> Report:
    """Checks a plan or a trajectory file against a strategy with the independent validator.

    The report is truthy when valid; report.violation is the first violation found, and
    report.margins how far inside its region every constraint stayed, sample by sample.
    """
    return _stratagem.check(strategy, trajectory, robot, scene, [Path(p) for p in package_paths])


class Learned:
    """A learned strategy with its learning report (the stratagem.learn-report/1 dict)."""

    def __init__(self, strategy: Strategy, report: Dict[str, Any]):
        self.strategy = strategy
        self.report = report

    def __repr__(self) -> str:
        return f"<stratagem.Learned {self.strategy!r}>"


def learn(demos: Sequence[Union[Demonstration, PathLike]], segmenter: Optional[PathLike] = None,
          true_keyframes: bool = False, robot: Optional[PathLike] = None,
          scene: Optional[PathLike] = None, name: str = "learned", padding: float = 0.001,
          max_per_arc: int = 3, max_per_node: int = 2, grow: bool = True) -> Learned:
    """Learns a strategy from demonstrations (Demonstration objects or CSV files), as
    `stratagem learn` does: keyframes by the shipped segmenter (or `segmenter`, or the
    demonstrations' own with true_keyframes), then each arc's and node's constraints.
    robot and scene are written as the strategy's defaults; with a scene, constraints are only
    in the frames of its objects and features.
    """
    items = [d if isinstance(d, Demonstration) else Path(d) for d in demos]
    learned, report = _stratagem.learn(
        items, None if segmenter is None else Path(segmenter), true_keyframes,
        None if robot is None else Path(robot), None if scene is None else Path(scene), name,
        padding, max_per_arc, max_per_node, grow)
    return Learned(learned, json.loads(report))


def demo_gen(strategy: Union[Strategy, PathLike], n: int = 5, seed: int = 1,
             robot: Union[Robot, PathLike, None] = None,
             scene: Union[Scene, PathLike, None] = None, output: Optional[PathLike] = None,
             name: Optional[str] = None, task_area: float = 0.15, grasp_yaw_deg: float = 0.0,
             package_paths: Sequence[PathLike] = ()) -> List[Demonstration]:
    """Makes n synthetic human-like demonstrations of a strategy, as `stratagem demo-gen` does
    (objects placed anew within task_area metres, the grasp turned within grasp_yaw_deg).
    With output, each is also written there as NAME_01.csv + .yaml. Those that cannot be
    planned are left out. KeyboardInterrupt stops it.
    """
    return _stratagem.demo_gen(strategy, n, seed, robot, scene,
                               None if output is None else Path(output), name, task_area,
                               grasp_yaw_deg, [Path(p) for p in package_paths])


def execute(strategy: Union[Strategy, PathLike], trajectory: Union[Plan, PathLike],
            robot: Union[Robot, PathLike, None] = None, scene: Union[Scene, PathLike, None] = None,
            world: Union[Scene, PathLike, None] = None, perturb: Optional[int] = None,
            seed: int = 1, replan: bool = True, replan_budget: float = 2.0,
            package_paths: Sequence[PathLike] = (), grip: str = "weld") -> Execution:
    """Runs a plan (or a trajectory file) in MuJoCo, as `stratagem execute` does.

    world is the world as it really is (the plan's scene by default); perturb draws one from a
    seed (the grasped objects moved). grip is how grasps hold their objects, as `execute
    --grip`: "weld" or "fingers" (ValueError otherwise). The result has numpy samples (times, q, q_ref, forces,
    objects), events, the monitor's margins, and success. KeyboardInterrupt stops it.
    """
    return _stratagem.execute(strategy, trajectory, robot, scene, world, perturb, seed, replan,
                              replan_budget, [Path(p) for p in package_paths], grip)


def view(strategy: Union[Strategy, PathLike], motion: Union[Plan, Execution, PathLike],
         output: Optional[PathLike] = None, robot: Union[Robot, PathLike, None] = None,
         scene: Union[Scene, PathLike, None] = None, rate: float = 30.0, title: str = "",
         package_paths: Sequence[PathLike] = ()) -> str:
    """Draws a plan, an execution, or a trajectory or execution file as one self-contained web
    page, as `stratagem view` does: the robot and scene over time, the active arcs' regions in
    their frames (green while they hold), the strategy graph, the margins and, for an execution,
    the sensed forces. Returns the page's HTML; with output, also writes it there.
    """
    return _stratagem.view(strategy, motion, None if output is None else Path(output), robot,
                           scene, rate, title, [Path(p) for p in package_paths])
