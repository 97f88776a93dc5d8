"""Shared helpers of the fwdkin Python tests: the reference data folder."""

import json
import pathlib

import pytest

DATA = pathlib.Path(__file__).parent / "data"
REFERENCE = DATA / "reference"
ROBOTS = DATA / "robots"
URDF_ROBOTS = ["panda", "ur5", "iiwa14", "kinova_j2s6s200", "solo12"]


def reference(name):
    """A reference JSON file (see data/reference/README.md)."""
    return json.loads((REFERENCE / name).read_text())


@pytest.fixture(scope="session")
def panda():
    import fwdkin

    return fwdkin.load(str(ROBOTS / "panda.urdf"))
