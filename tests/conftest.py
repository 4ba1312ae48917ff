import os
from pathlib import Path

import pytest

import emot  # noqa: F401  (picks MuJoCo's GL backend before any test module imports mujoco)


@pytest.fixture(autouse=True, scope="session")
def _own_trust_store(tmp_path_factory):
    """Task files the tests run are remembered in a store of their own, not the user's."""
    os.environ["XDG_STATE_HOME"] = str(tmp_path_factory.mktemp("state"))

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"
REFERENCE = SHARED / "reference"


@pytest.fixture
def sr_csv() -> Path:
    """Ferreira's 10 fitness cases; shipped in tests/data so the suite runs without shared/."""
    return ROOT / "tests" / "data" / "ferreira2001-sr.csv"
