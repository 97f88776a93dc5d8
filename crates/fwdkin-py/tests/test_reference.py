"""fwdkin from Python against the same independent reference poses the Rust
tests use (Pinocchio / yourdfpy for URDF, Robotics Toolbox for DH, scipy
expm for POE, modern_robotics for screw axes), to 1e-9."""

import numpy as np
import pytest

import fwdkin
from conftest import REFERENCE, ROBOTS, URDF_ROBOTS, reference

TOL = 1e-9
# Every reference file starts with q = 0, outside some limits on purpose.
pytestmark = pytest.mark.filterwarnings("ignore::fwdkin.LimitWarning")


@pytest.mark.parametrize("robot", URDF_ROBOTS)
def test_every_link_of_every_urdf_case_matches_the_reference(robot):
    ref = reference(f"{robot}.json")
    model = fwdkin.load(str(REFERENCE / ref["urdf"]))
    links = ref["links"]
    assert set(links) <= set(model.frames)
    for case in ref["cases"]:
        poses = model.fk(case["q"], frames=links)  # q as a dict {joint: value}
        want = np.array([case["poses"][link] for link in links])
        np.testing.assert_allclose(poses, want, rtol=0, atol=TOL)


@pytest.mark.parametrize("robot", URDF_ROBOTS)
def test_urdf_batch_of_all_cases_matches_the_reference(robot):
    ref = reference(f"{robot}.json")
    model = fwdkin.load(str(REFERENCE / ref["urdf"]))
    q = np.array([[case["q"][v] for v in model.variables] for case in ref["cases"]])
    links = ref["links"]
    poses = model.fk(q, frames=links)
    want = np.array([[case["poses"][link] for link in links] for case in ref["cases"]])
    assert poses.shape == (len(ref["cases"]), len(links), 4, 4)
    np.testing.assert_allclose(poses, want, rtol=0, atol=TOL)


def dh_model(ref):
    links = ref["links"]
    return fwdkin.Model.from_dh(
        [[l["theta"], l["d"], l["a"], l["alpha"]] for l in links],
        modified=ref["convention"] == "modified",
        types=["P" if l["type"] == "prismatic" else "R" for l in links],
        offsets=[l["offset"] for l in links],
        base=ref["base"],
        tool=ref["tool"],
    )


@pytest.mark.parametrize("name", ["puma560", "panda", "ur5", "stanford", "cobra600"])
def test_dh_tables_match_robotics_toolbox(name):
    ref = reference(f"dh/{name}.json")
    assert not any(l["flip"] for l in ref["links"])
    model = dh_model(ref)
    q = np.array([case["q"] for case in ref["cases"]])
    np.testing.assert_allclose(model.fk(q), [c["fkine"] for c in ref["cases"]], rtol=0, atol=TOL)
    n = len(ref["links"])
    frames = [f"link{i}" for i in range(n + 1)]
    all_frames = model.fk(q, frames=frames)
    np.testing.assert_allclose(all_frames, [c["fkine_all"] for c in ref["cases"]], rtol=0, atol=TOL)


def toml_list(rows):
    return "[" + ", ".join("[" + ", ".join(repr(float(x)) for x in r) + "]" for r in rows) + "]"


@pytest.mark.parametrize("name", ["scara_rrpr", "rhino_prrrrr"])
def test_poe_chains_match_scipy_expm(name, tmp_path):
    ref = reference(f"poe/{name}.json")
    types = ", ".join('"prismatic"' if t == 1 else '"revolute"' for t in ref["type"])
    path = tmp_path / f"{name}.toml"
    path.write_text(
        f'name = "{name}"\n[poe]\naxes = {toml_list(ref["H"])}\n'
        f'offsets = {toml_list(ref["P"] + [[0, 0, 0]])}\ntypes = [{types}]\n'
    )
    model = fwdkin.load(path)
    q = np.array([c["q"] for c in ref["cases"]])
    np.testing.assert_allclose(model.fk(q), [c["T"] for c in ref["cases"]], rtol=0, atol=TOL)


@pytest.mark.parametrize("name", ["ur5_space", "ur5_body", "rrprrr_space"])
def test_screw_axes_match_modern_robotics(name, tmp_path):
    ref = reference(f"screw/{name}.json")
    path = tmp_path / f"{name}.toml"
    path.write_text(
        f'name = "{name}"\n[screw]\nframe = "{ref["frame"]}"\n'
        f'axes = {toml_list(ref["axes"])}\nhome = {toml_list(ref["home"])}\n'
    )
    model = fwdkin.load(path)
    q = np.array([c["q"] for c in ref["cases"]])
    np.testing.assert_allclose(model.fk(q), [c["T"] for c in ref["cases"]], rtol=0, atol=TOL)


def test_urdf_from_string_equals_the_file():
    text = (ROBOTS / "ur5.urdf").read_text()
    a = fwdkin.Model.from_urdf_string(text)
    b = fwdkin.load(ROBOTS / "ur5.urdf")
    q = np.random.default_rng(1).uniform(-3, 3, (20, 6))
    np.testing.assert_array_equal(a.fk(q, frames="all"), b.fk(q, frames="all"))
