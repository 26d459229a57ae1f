"""Robot, Scene and Strategy: loading, numpy shapes and dtypes, errors with file and line."""
import numpy as np
import pytest

import stratagem


def test_robot_loads_with_limits_as_float_arrays(robot):
    assert robot.name and robot.dof == len(robot.joint_names)
    for limits in (robot.lower, robot.upper, robot.velocity, robot.start):
        assert isinstance(limits, np.ndarray)
        assert limits.dtype == np.float64 and limits.shape == (robot.dof,)
    assert np.all(robot.lower <= robot.upper)
    assert set(robot.groups) >= {"H1", "H2"}


def test_fk_gives_a_rigid_4x4_pose_per_link(robot):
    poses = robot.fk(robot.start)
    assert set(poses) == set(robot.links)
    for pose in poses.values():
        assert pose.shape == (4, 4) and pose.dtype == np.float64
        np.testing.assert_allclose(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), atol=1e-9)
        np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])


def test_fk_moves_the_tcp_when_a_joint_moves(robot):
    q = robot.start.copy()
    before = robot.tcp(q, "H1")
    q[robot.groups["H1"][0]] += 0.3
    after = robot.tcp(q, "H1")
    assert np.linalg.norm(after[:3, 3] - before[:3, 3]) > 0.05


def test_fk_refuses_a_configuration_of_the_wrong_size(robot):
    with pytest.raises(ValueError, match="joints"):
        robot.fk(np.zeros(robot.dof + 1))


def test_check_reports_collisions_and_clearance(robot, kitchen):
    free = robot.check(kitchen.start(robot), kitchen)
    assert free["collision"] is False and free["min_clearance"] > 0
    q = kitchen.start(robot).copy()
    h1 = robot.groups["H1"]
    q[h1[1]] = robot.upper[h1[1]]  # fold the arm into the table
    q[h1[3]] = robot.lower[h1[3]]
    hit = robot.check(q, kitchen)
    assert hit["collision"] is True and hit["colliding"]
    assert all(len(pair) == 2 for pair in hit["colliding"])


def test_scene_objects_and_poses(kitchen):
    assert "Cup" in kitchen.objects and "Table" in kitchen.objects
    assert kitchen.pose("Table").shape == (4, 4)
    assert kitchen.held_by("Cup") == "H2" and kitchen.held_by("Table") is None
    with pytest.raises(ValueError):
        kitchen.pose("Nothing")


def test_strategy_loads_with_its_nodes_and_arcs(data):
    strategy = stratagem.Strategy.load(data / "strategies/pour_in.yaml")
    assert strategy.name == "pour_in"
    assert strategy.nodes[0] == "start"
    assert all(a in strategy.nodes and b in strategy.nodes for a, b in strategy.arcs)
    assert strategy.robot.name == "bimanual_lwr.yaml"
    assert "strategy: pour_in" in strategy.to_yaml()


SLIDE = {
    "strategy": "slide_from_python",
    "robot": "robots/bimanual_lwr.yaml",
    "scene": "scenes/kitchen.yaml",
    "nodes": [
        {"id": "start"},
        {"id": "end", "constraints": [
            {"object": "Cup", "quantity": "position",
             "region": {"type": "box", "frame": "Table.top",
                        "min": [-0.01, -0.265, 0.07], "max": [0.05, -0.205, 0.09]}}]},
    ],
    "arcs": [{"from": "start", "to": "end", "duration": [0.5, 10], "moving": ["H2"]}],
}


def test_strategy_from_dict_resolves_files_against_the_folder(data):
    strategy = stratagem.Strategy.from_dict(SLIDE, folder=data)
    assert strategy.nodes == ["start", "end"] and strategy.arcs == [("start", "end")]
    assert strategy.robot == data / "robots/bimanual_lwr.yaml"


def test_strategy_from_dict_errors_name_the_key_and_line(data):
    bad = dict(SLIDE, arcs=[{"from": "start", "to": "end", "duration": [10, 0.5]}])
    with pytest.raises(stratagem.InputError) as error:
        stratagem.Strategy.from_dict(bad, folder=data)
    assert error.value.file.endswith("<dict>") and error.value.line > 1
    assert error.value.key == "duration"
    with pytest.raises(TypeError):
        stratagem.Strategy.from_dict([1, 2])


def test_input_errors_carry_file_line_column_key_and_value(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("strategy: x\nnodes:\n  - id: start\n  - id: end\narcs:\n"
                   "  - {from: start, to: end, duration: [0.5, -1]}\n")
    with pytest.raises(stratagem.InputError) as error:
        stratagem.Strategy.load(bad)
    e = error.value
    assert e.file == str(bad) and e.line == 6 and e.column > 0
    assert e.key == "duration" and e.value and e.problem
    assert str(bad) in str(e)


def test_a_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(stratagem.InputError):
        stratagem.Robot.load(tmp_path / "none.yaml")
    with pytest.raises(stratagem.InputError):
        stratagem.Scene.load(tmp_path / "none.yaml")


def test_data_dir_holds_the_shipped_files():
    assert (stratagem.data_dir() / "models/segmenter.json").is_file()
    assert (stratagem.data_dir() / "strategies/pour_in.yaml").is_file()
