"""execute: a force grasp run in MuJoCo from Python, numpy samples, events, files."""
import json

import numpy as np
import pytest

import stratagem


@pytest.fixture(scope="module")
def grasp(data):
    strategy = stratagem.Strategy.load(data / "strategies/force_grasp.yaml")
    return strategy, stratagem.plan(strategy, seed=1)


def test_execute_returns_numpy_samples_and_the_events(grasp, tmp_path):
    strategy, plan = grasp
    assert plan.solved
    run = stratagem.execute(strategy, plan, perturb=3)
    assert run.success and bool(run), run.message
    n = len(run.times)
    assert run.q.shape == (n, plan.q.shape[1]) and run.q.dtype == np.float64
    assert run.q_ref.shape == run.q.shape
    assert run.forces["F1"].shape == (n, 3)
    assert run.objects["Block"].shape == (n, 7)
    kinds = [e["kind"] for e in run.events]
    assert "conditional_arc" in kinds and "attach" in kinds
    assert run.node_times["end"] > run.node_times["grasped"]
    assert any(m["where"].startswith("arc ") for m in run.monitor)
    run.save(tmp_path / "grasp.execution.json")
    document = json.loads((tmp_path / "grasp.execution.json").read_text())
    assert document["format"] == "stratagem.execution/1"
    assert document["outcome"]["success"] is True
    assert "Block" in document["world"]["perturbation"]
    run.save_trajectory(tmp_path / "executed.json")
    assert json.loads((tmp_path / "executed.json").read_text())["format"] == "stratagem.trajectory/1"


def test_execute_refuses_a_world_with_other_objects(grasp, data, tmp_path):
    strategy, plan = grasp
    world = tmp_path / "world.yaml"
    world.write_text((data / "scenes/table_grasp.yaml").read_text().replace("Block:", "Brick:"))
    with pytest.raises(stratagem.InputError) as error:
        stratagem.execute(strategy, plan, world=world)
    assert error.value.value in ("Brick", "Block")


def test_execute_with_the_fingers_grip_and_a_bad_grip(grasp, tmp_path):
    strategy, plan = grasp
    run = stratagem.execute(strategy, plan, perturb=3, grip="fingers")
    assert run.success, run.message
    run.save(tmp_path / "fingers.execution.json")
    document = json.loads((tmp_path / "fingers.execution.json").read_text())
    assert document["simulator"]["grip"] == "fingers"
    with pytest.raises(ValueError, match="grip: expected weld or fingers, got 'glue'"):
        stratagem.execute(strategy, plan, grip="glue")
