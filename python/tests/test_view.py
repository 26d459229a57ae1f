"""view: a plan, an execution and a file drawn as pages from Python, on the library's face."""
import json
import re

import pytest

import stratagem


def embedded(html):
    """The data a page embeds."""
    text = re.search(r'<script id="stratagem-data" type="application/json">(.*?)</script>',
                     html, re.S).group(1)
    return json.loads(text)


def test_view_of_a_plan_writes_a_page_with_its_node_times(data, tmp_path):
    strategy = stratagem.Strategy.load(data / "strategies/pour_in.yaml")
    plan = stratagem.plan(strategy, seed=1)
    html = stratagem.view(strategy, plan, tmp_path / "pour_in.html")
    assert (tmp_path / "pour_in.html").read_text() == html
    page = embedded(html)
    assert page["format"] == "stratagem.view/1" and page["kind"] == "plan"
    assert {n["id"]: n["time"] for n in page["nodes"]} == pytest.approx(plan.node_times)
    assert page["robot"]["joint_names"] == stratagem.Robot.load(
        data / "robots/bimanual_lwr.yaml").joint_names
    assert any(r["shape"] == "cylinder" for r in page["regions"])


def test_view_of_an_execution_and_of_its_file_agree(data, tmp_path):
    strategy = stratagem.Strategy.load(data / "strategies/force_grasp.yaml")
    run = stratagem.execute(strategy, stratagem.plan(strategy, seed=1), perturb=3)
    run.save(tmp_path / "fg.execution.json")
    in_memory = embedded(stratagem.view(strategy, run))
    from_file = embedded(stratagem.view(strategy, tmp_path / "fg.execution.json"))
    assert in_memory["kind"] == "execution" and in_memory["outcome"]["success"]
    assert in_memory["events"] == from_file["events"]
    assert in_memory["forces"]["F1"]["thresholds"][0]["min"] == 5


def test_view_refuses_a_bad_rate_and_a_bad_file(data, tmp_path):
    strategy = data / "strategies/pour_in.yaml"
    (tmp_path / "bad.json").write_text('{"format": "stratagem.trajectory/1", "points": []}')
    with pytest.raises(ValueError, match="display rate"):
        stratagem.view(strategy, tmp_path / "bad.json", rate=0)
    with pytest.raises(stratagem.InputError) as error:
        stratagem.view(strategy, tmp_path / "bad.json")
    assert error.value.file.endswith("bad.json") and error.value.key == "joint_names"
