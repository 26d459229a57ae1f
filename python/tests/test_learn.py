"""demo_gen and learn: demonstrations as numpy arrays, learning with the shipped segmenter."""
import numpy as np
import pytest

import stratagem

SEQUENTIAL = "tests/data/planning/sequential.yaml"


@pytest.fixture(scope="module")
def demos(tmp_path_factory):
    from conftest import ROOT
    folder = tmp_path_factory.mktemp("demos")
    made = stratagem.demo_gen(ROOT / SEQUENTIAL, n=3, seed=4, output=folder)
    return folder, made


def test_demo_gen_writes_and_returns_the_demonstrations(demos):
    folder, made = demos
    assert len(made) == 3
    assert sorted(p.name for p in folder.glob("*.csv")) == [
        "sequential_01.csv", "sequential_02.csv", "sequential_03.csv"]
    demo = made[0]
    n = len(demo.times)
    assert demo.times.dtype == np.float64 and demo.times.shape == (n,)
    assert "Bottle" in demo.poses and demo.poses["Bottle"].shape == (n, 7)
    norms = np.linalg.norm(demo.poses["Bottle"][:, 3:], axis=1)
    np.testing.assert_allclose(norms, 1.0, atol=1e-6)
    assert demo.keyframes is not None and len(demo.keyframes) >= 2
    again = stratagem.Demonstration.load(folder / "sequential_01.csv")
    np.testing.assert_array_equal(again.times, demo.times)


def test_demo_gen_in_memory(data):
    from conftest import ROOT
    made = stratagem.demo_gen(ROOT / SEQUENTIAL, n=1, seed=4)
    assert len(made) == 1 and made[0].name == "sequential_01"


def test_learn_from_true_keyframes_gives_their_chain(demos, data, tmp_path):
    folder, made = demos
    learned = stratagem.learn(made, true_keyframes=True, robot=data / "robots/bimanual_lwr.yaml",
                              scene=data / "scenes/kitchen.yaml", name="lifted")
    assert learned.strategy.name == "lifted"
    assert len(learned.strategy.nodes) == len(made[0].keyframes)
    assert learned.report["format"] == "stratagem.learn-report/1"
    assert len(learned.report["arcs"]) == len(learned.strategy.arcs)
    learned.strategy.save(tmp_path / "lifted.yaml")
    assert stratagem.Strategy.load(tmp_path / "lifted.yaml").nodes == learned.strategy.nodes


def test_learn_with_the_shipped_segmenter_from_files(demos):
    folder, _ = demos
    learned = stratagem.learn(sorted(folder.glob("*.csv")))
    assert len(learned.strategy.nodes) >= 2


def test_learn_errors(demos, tmp_path):
    with pytest.raises(ValueError):
        stratagem.learn([])
    with pytest.raises(stratagem.InputError) as error:
        stratagem.learn([tmp_path / "none.csv"])
    assert error.value.file.endswith("none.csv")
    with pytest.raises(stratagem.InputError):
        stratagem.learn(demos[1], segmenter=tmp_path / "none.json")
