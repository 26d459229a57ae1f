"""Shared fixtures: the source tree's data, the CLI built beside the module, a temporary folder."""
import os
import shutil
from pathlib import Path

import pytest

import stratagem

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def data() -> Path:
    return ROOT / "data"


@pytest.fixture(scope="session")
def cli() -> str:
    """The stratagem executable of the same build (ctest sets STRATAGEM_CLI)."""
    path = os.environ.get("STRATAGEM_CLI") or shutil.which("stratagem")
    if not path:
        pytest.fail("set STRATAGEM_CLI to the stratagem executable")
    return path


@pytest.fixture(scope="session")
def robot(data) -> stratagem.Robot:
    return stratagem.Robot.load(data / "robots/bimanual_lwr.yaml")


@pytest.fixture(scope="session")
def kitchen(data) -> stratagem.Scene:
    return stratagem.Scene.load(data / "scenes/kitchen.yaml")
