#!/usr/bin/env python3
"""The Python face's overhead on a plan: stratagem.plan against the library call the CLI makes.

Runs, alternating in one process (the machine's load hits both alike), rounds of the Google
Benchmark of api::planStrategy on D2.3 (build/bench/api/api_bench, C++) and of
stratagem.plan(...) on the same strategy, robot, scene and seed; prints both medians and the
difference.

    PYTHONPATH=build/python python3 python/bench/plan_overhead.py [--rounds 5] [--calls 200]
"""
import argparse
import json
import statistics
import subprocess
import time
from pathlib import Path

import stratagem

ROOT = Path(__file__).resolve().parents[2]


def cpp_median_ms(binary: Path) -> float:
    out = subprocess.run([str(binary), "--benchmark_format=json", "--benchmark_repetitions=3",
                          "--benchmark_min_time=0.5", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    rows = json.loads(out)["benchmarks"]
    return next(r["real_time"] for r in rows if r.get("aggregate_name") == "median")


def python_median_ms(strategy, robot, scene, calls: int) -> float:
    times = []
    for _ in range(calls):
        began = time.perf_counter()
        plan = stratagem.plan(strategy, robot=robot, scene=scene, seed=1)
        times.append((time.perf_counter() - began) * 1e3)
        assert plan.solved
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--calls", type=int, default=200)
    parser.add_argument("--bench", default=str(ROOT / "build/bench/api/api_bench"))
    args = parser.parse_args()
    data = stratagem.data_dir()
    strategy = stratagem.Strategy.load(data / "strategies/d2_3_slide.yaml")
    robot = stratagem.Robot.load(strategy.robot)
    scene = stratagem.Scene.load(strategy.scene)
    cpp, py = [], []
    for _ in range(args.rounds):
        cpp.append(cpp_median_ms(Path(args.bench)))
        py.append(python_median_ms(strategy, robot, scene, args.calls))
    c, p = statistics.median(cpp), statistics.median(py)
    print(f"D2.3, seed 1, {args.rounds} rounds: C++ api::planStrategy median {c:.3f} ms "
          f"(round medians {', '.join(f'{x:.3f}' for x in cpp)})")
    print(f"                         stratagem.plan median {p:.3f} ms "
          f"(round medians {', '.join(f'{x:.3f}' for x in py)})")
    print(f"Python overhead: {p - c:.3f} ms per plan")


if __name__ == "__main__":
    main()
