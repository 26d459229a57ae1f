#!/usr/bin/env python3
"""Plans the pour-in (the paper's experiment A) and plots its joint paths with the node times.

    python3 examples/python/plan_pour_in.py [-o pour_in.png] [--seed 1]

Each arm's joints get a panel; the dashed lines are the strategy's node times.
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt
import numpy as np

import stratagem


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="pour_in.png", help="the figure to write")
    parser.add_argument("--seed", type=int, default=1, help="planner seed")
    args = parser.parse_args()

    strategy = stratagem.Strategy.load(stratagem.data_dir() / "strategies/pour_in.yaml")
    robot = stratagem.Robot.load(strategy.robot)
    plan = stratagem.plan(strategy, robot=robot, seed=args.seed)
    if not plan.solved:
        raise SystemExit(f"no plan: {plan.status}: {plan.message}")
    report = stratagem.check(strategy, plan)
    print(f"{plan}: {plan.times[-1]:.2f} s, validator: {'valid' if report else report.violation}")

    arms = [name for name in ("H1", "H2") if name in robot.groups]
    figure, axes = plt.subplots(len(arms), 1, sharex=True, figsize=(9, 3 * len(arms)))
    for axis, arm in zip(np.atleast_1d(axes), arms):
        for index in robot.groups[arm]:
            axis.plot(plan.times, np.degrees(plan.q[:, index]), label=robot.joint_names[index])
        for node, t in sorted(plan.node_times.items(), key=lambda item: item[1]):
            axis.axvline(t, color="grey", linestyle="--", linewidth=0.8)
            axis.annotate(node, (t, 1.0), xycoords=("data", "axes fraction"), rotation=90,
                          va="top", ha="right", fontsize=8, color="grey")
        axis.set_ylabel(f"{arm} joints (deg)")
        axis.legend(fontsize=7, ncol=4, loc="lower left")
    np.atleast_1d(axes)[-1].set_xlabel("time (s)")
    figure.suptitle(f"{strategy.name} on {robot.name}, seed {args.seed}")
    figure.tight_layout()
    figure.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
