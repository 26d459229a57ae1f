"""plan and check: numpy results, the CLI's plan for the same seed, cancellation, errors."""
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import stratagem

D23 = "strategies/d2_3_slide.yaml"


@pytest.fixture(scope="module")
def slide(data):
    return stratagem.Strategy.load(data / D23)


@pytest.fixture(scope="module")
def planned(slide):
    return stratagem.plan(slide, seed=1, budget=20)


def test_plan_returns_numpy_times_and_configurations(planned, robot, slide):
    assert planned.solved and planned.status == "solved" and planned.message == ""
    n = len(planned.times)
    assert planned.times.dtype == np.float64 and planned.times.shape == (n,)
    assert planned.q.dtype == np.float64 and planned.q.shape == (n, robot.dof)
    assert planned.times[0] == 0 and np.all(np.diff(planned.times) > 0)
    assert set(planned.node_times) == set(slide.nodes)
    assert planned.node_times["end"] == pytest.approx(planned.times[-1])
    assert planned.stats["iterations"] > 0 and planned.stats["time_s"] > 0
    assert planned.joint_names == robot.joint_names


def test_the_validator_accepts_the_plan_and_refuses_a_broken_one(planned, slide, tmp_path):
    report = stratagem.check(slide, planned)
    assert report.valid and bool(report) and report.violation is None and report.samples > 0
    path = tmp_path / "slide.json"
    planned.save(path)
    assert stratagem.check(slide, path).valid
    broken = json.loads(path.read_text())
    broken["node_times"]["end"] += 100.0
    path.write_text(json.dumps(broken))
    report = stratagem.check(slide, path)
    assert not report.valid
    assert report.violation["kind"] == "node_time" and report.violation["time"] > 100


def test_same_seed_same_plan_as_the_cli(planned, data, cli, tmp_path):
    ours = tmp_path / "python.json"
    theirs = tmp_path / "cli.json"
    planned.save(ours)
    subprocess.run([cli, "plan", str(data / D23), "--seed", "1", "--budget", "20", "-o",
                    str(theirs)], check=True, capture_output=True)
    a, b = json.loads(ours.read_text()), json.loads(theirs.read_text())
    assert a["points"] == b["points"] and a["node_times"] == b["node_times"]
    assert a["planner"]["seed"] == b["planner"]["seed"] == 1
    assert a["planner"]["iterations"] == b["planner"]["iterations"]  # time_s alone may differ


def test_planner_parameters_are_keywords(slide):
    plan = stratagem.plan(slide, seed=2, budget=20, tick_seconds=0.02, projector="rgd",
                          shortcut=False, retime=False)
    assert plan.solved
    assert np.allclose(np.diff(plan.times), 0.02)


def test_bad_arguments_are_value_and_type_errors(slide):
    with pytest.raises(ValueError, match="budget"):
        stratagem.plan(slide, budget=-1)
    with pytest.raises(ValueError, match="unknown planner"):
        stratagem.plan(slide, planner="nope")
    with pytest.raises(ValueError, match="projector"):
        stratagem.plan(slide, projector="nope")
    with pytest.raises(TypeError, match="bogus"):
        stratagem.plan(slide, bogus=1)


def test_bad_files_are_input_errors(data, tmp_path):
    with pytest.raises(stratagem.InputError) as error:
        stratagem.plan(data / D23, robot=tmp_path / "none.yaml")
    assert error.value.file.endswith("none.yaml")
    with pytest.raises(stratagem.InputError) as error:
        stratagem.check(data / D23, tmp_path / "none.json")


def test_an_unsolved_plan_is_returned_not_raised(data):
    # the plain RRT ignores the constraints and seldom meets them: it runs out of its budget
    plan = stratagem.plan(data / "strategies/pour_in.yaml", planner="birrt", budget=0.2)
    assert not plan.solved and plan.status == "timeout"
    assert plan.q.shape == (0, 0) or plan.q.shape[0] == 0
    with pytest.raises(ValueError):
        plan.save("never.json")


def test_keyboard_interrupt_cancels_planning(data):
    budget = 60.0
    threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()  # as Ctrl-C does
    began = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        stratagem.plan(data / "strategies/pour_in.yaml", planner="birrt", budget=budget)
    # cancelled through the termination condition, not run to the end of the budget
    assert time.monotonic() - began < budget / 2


def test_the_report_gives_every_constraints_margins(planned, slide):
    report = stratagem.check(slide, planned)
    assert report.margins
    for margin in report.margins:
        assert margin["where"].startswith(("arc ", "node "))
        assert margin["times"].dtype == np.float64
        assert margin["times"].shape == margin["values"].shape
        assert margin["min"] == pytest.approx(margin["values"].min())
        assert margin["min"] >= -1e-4  # a valid plan: inside, up to the validator's tolerance
