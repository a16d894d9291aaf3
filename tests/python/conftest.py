"""pytest setup for the Python package: docksim from PYTHONPATH (.ci/run sets build/python), else
from the default build directory; the source tree and the CLI for the tests that compare with it."""

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
try:
    import docksim  # noqa: F401
except ImportError:
    sys.path.insert(0, str(ROOT / "build" / "python"))
    import docksim  # noqa: F401


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def cli() -> str:
    from docksim._paths import cli_path

    path = cli_path()
    assert os.access(path, os.X_OK), f"the docksim CLI is not built: {path}"
    return path


@pytest.fixture(scope="session")
def scenarios(root: Path) -> Path:
    return root / "scenarios"


@pytest.fixture(scope="session")
def ppo_policy(root: Path) -> Path:
    return root / "assets" / "policies" / "paper-2d-ppo.npz"
