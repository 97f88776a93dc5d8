"""The Python API: loading, introspection, pickling, errors, and every
result checked against numbers computed here independently (numpy
rotation formulas, finite differences, closed forms)."""

import math
import pathlib
import pickle
import warnings

import numpy as np
import pytest

import fwdkin
from conftest import ROBOTS, reference


@pytest.fixture(scope="module")
def puma():
    return fwdkin.load("builtin:puma560")


@pytest.fixture(scope="module")
def panda():
    return fwdkin.load(ROBOTS / "panda.urdf")


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def rodrigues(axis, angle):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


# ---- loading and introspection -------------------------------------------------


def test_puma560_tool_pose_at_zero_is_the_toolbox_one():
    T = fwdkin.load("builtin:puma560").fk([0] * 6)
    assert T.shape == (4, 4)
    np.testing.assert_allclose(T[3], [0, 0, 0, 1])
    # Corke's puma560 at qz: tool at (a2 + ..., -d3, d1 + ...) as Robotics Toolbox prints it.
    np.testing.assert_allclose(T[:3, 3], [0.4521, -0.15005, 1.10363], atol=1e-12)


def test_builtins_lists_names_with_descriptions():
    b = fwdkin.builtins()
    assert "puma560" in b and "planar2r" in b and isinstance(b["puma560"], str)
    for name in b:
        assert fwdkin.load(f"builtin:{name}").dof >= 1


def test_load_takes_a_path_object(panda):
    m = fwdkin.load(pathlib.Path(ROBOTS / "panda.urdf"))
    assert m.frames == panda.frames


def test_introspection(panda):
    assert panda.name == "panda"
    assert panda.dof == 8 == len(panda.variables)
    assert panda.variables[0] == "panda_joint1" and panda.variables[-1] == "panda_finger_joint1"
    assert "panda_hand_tcp" in panda.frames and "panda_link0" in panda.links
    assert set(panda.end_effectors) == {"panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"}
    lim = panda.limits
    assert lim.shape == (8, 2) and lim.dtype == np.float64
    np.testing.assert_allclose(lim[3], [-3.0718, -0.0698])
    info = panda.info()
    assert info["dof"] == 8 and info["variables"][3]["lower"] == -3.0718
    mimic = [j for j in info["joints"] if j["mimic"]]
    assert mimic[0]["name"] == "panda_finger_joint2" and mimic[0]["mimic"] == "panda_finger_joint1"
    assert repr(panda).startswith("<fwdkin.Model 'panda': 8 joint variables")


def test_continuous_joints_have_infinite_limits():
    m = fwdkin.load(ROBOTS / "kinova_j2s6s200.urdf")
    lim = m.limits
    assert np.isinf(lim).any() and (lim[:, 0] < lim[:, 1]).all()


def test_from_dh_equals_the_builtin_puma(puma):
    # Corke's puma560 DH table (standard), as Robotics Toolbox has it.
    links = reference("dh/puma560.json")["links"]
    m = fwdkin.Model.from_dh(np.array([[l["theta"], l["d"], l["a"], l["alpha"]] for l in links]))
    q = np.random.default_rng(0).uniform(-0.7, 0.7, (10, 6))
    np.testing.assert_allclose(m.fk(q), puma.fk(q), rtol=0, atol=1e-12)


def test_from_dh_with_prismatic_joint_base_and_tool():
    base = np.eye(4)
    base[2, 3] = 0.5
    tool = np.eye(4)
    tool[0, 3] = 0.1
    m = fwdkin.Model.from_dh([[0, 0, 1, 0], [0, 0, 0, 0]], types=["R", "P"], base=base, tool=tool, offsets=[0.1, 0])
    T = m.fk([0.2, 0.3])
    # Rz(q1 + 0.1) Tx(1) then Tz(q2), then the tool's 0.1 along x, above a base 0.5 up.
    c, s = math.cos(0.3), math.sin(0.3)
    np.testing.assert_allclose(T[:3, 3], [1.1 * c, 1.1 * s, 0.8], atol=1e-15)


def test_from_dh_checks_its_table():
    with pytest.raises(ValueError, match=r"expected shape \(n, 4\)"):
        fwdkin.Model.from_dh([[0, 0, 1]])
    with pytest.raises(ValueError, match="types"):
        fwdkin.Model.from_dh([[0, 0, 1, 0]], types=["X"])
    with pytest.raises(ValueError, match="offsets: expected 1 entries"):
        fwdkin.Model.from_dh([[0, 0, 1, 0]], offsets=[0, 0])
    bad = np.eye(4)
    bad[0, 0] = 2
    with pytest.raises(fwdkin.Error, match="base"):
        fwdkin.Model.from_dh([[0, 0, 1, 0]], base=bad)


def test_from_ets_with_parameters():
    m = fwdkin.Model.from_ets("Rz(q1) Tx(l1) Rz(q2) Tx(0.5)", params={"l1": 1.0})
    p = m.positions([0.0, math.pi / 2])
    np.testing.assert_allclose(p, [1.0, 0.5, 0.0], atol=1e-15)
    with pytest.raises(fwdkin.Error, match=r"1:\d+: in ETS string"):
        fwdkin.Model.from_ets("Rz(q1) Tq(2)")


# ---- errors and warnings --------------------------------------------------------


def test_error_is_a_value_error():
    assert issubclass(fwdkin.Error, ValueError)


def test_missing_file_is_file_not_found():
    with pytest.raises(FileNotFoundError, match="nope.urdf"):
        fwdkin.load("/nonexistent/nope.urdf")


def test_bad_urdf_names_file_line_and_column():
    text = '<robot name="r">\n  <link name="a"/>\n  <joint name="j" type="revolute">\n</robot>\n'
    with pytest.raises(fwdkin.Error, match=r"^bad\.urdf:\d+:\d+: "):
        fwdkin.Model.from_urdf_string(text, "bad.urdf")


def test_bad_toml_file_names_file_line_and_column(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('name = "x"\n[dh\n')
    with pytest.raises(fwdkin.Error, match=r"bad\.toml:2:\d+: "):
        fwdkin.load(path)


def test_unknown_builtin_and_frame_and_joint(puma):
    with pytest.raises(fwdkin.Error, match="available: planar2r"):
        fwdkin.load("builtin:pumaa")
    with pytest.raises(fwdkin.Error, match="nope"):
        puma.fk([0] * 6, "nope")
    with pytest.raises(fwdkin.Error, match="several end-effector frames"):
        fwdkin.load(ROBOTS / "panda.urdf").fk(np.full(8, -1.0))
    with pytest.raises(ValueError, match="not both"):
        puma.fk([0] * 6, "tool", frames="all")
    with pytest.raises(ValueError, match="frames='tool'"):
        puma.fk([0] * 6, frames="tool")


def test_load_warnings_are_python_warnings():
    text = (
        '<robot name="r"><link name="a"/><link name="b"/>'
        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>'
        "</robot>"
    )
    with pytest.warns(fwdkin.LoadWarning, match="j"):
        m = fwdkin.Model.from_urdf_string(text, "w.urdf")
    assert m.dof == 1


# ---- pickling -------------------------------------------------------------------


def test_pickle_round_trips_every_kind_of_model(tmp_path, puma, panda):
    toml = tmp_path / "m.toml"
    toml.write_text('name = "m"\nets = "Rz(q1) Tx(1) Rz(q2) Tx(1)"\n')
    models = [
        puma,
        panda,
        fwdkin.Model.from_dh([[0, 0, 1, 0], [0, 0, 1, 0]], name="two"),
        fwdkin.Model.from_ets("Rz(q1) Tx(l)", params={"l": 2.0}),
        fwdkin.load(toml),
    ]
    for m in models:
        back = pickle.loads(pickle.dumps(m))
        assert back.frames == m.frames and back.variables == m.variables and back.name == m.name
        q = np.random.default_rng(0).uniform(-0.5, 0.5, (4, m.dof))
        q[:, :] = np.clip(q, m.limits[:, 0], m.limits[:, 1])
        np.testing.assert_array_equal(back.fk(q, frames="all"), m.fk(q, frames="all"))


# ---- results against independent numbers -----------------------------------------


@pytest.fixture(scope="module")
def poses(puma):
    q = np.random.default_rng(4).uniform(-0.7, 0.7, (50, 6))
    return q, puma.fk(q)


def test_quaternion_is_the_rotation_with_w_non_negative(puma, poses):
    q, T = poses
    x = puma.pose_vector(q, repr="quat")
    assert x.shape == (50, 7)
    np.testing.assert_array_equal(x[:, :3], T[:, :3, 3])
    w, qx, qy, qz = x[:, 3:].T
    assert (w >= 0).all()
    np.testing.assert_allclose(np.linalg.norm(x[:, 3:], axis=1), 1, atol=1e-15)
    R = np.stack(
        [
            [1 - 2 * (qy**2 + qz**2), 2 * (qx * qy - w * qz), 2 * (qx * qz + w * qy)],
            [2 * (qx * qy + w * qz), 1 - 2 * (qx**2 + qz**2), 2 * (qy * qz - w * qx)],
            [2 * (qx * qz - w * qy), 2 * (qy * qz + w * qx), 1 - 2 * (qx**2 + qy**2)],
        ]
    ).transpose(2, 0, 1)
    np.testing.assert_allclose(R, T[:, :3, :3], atol=1e-14)


def test_rpy_zyz_axis_angle_and_rotvec_rebuild_the_rotation(puma, poses):
    q, T = poses
    for i in range(len(q)):
        R = T[i, :3, :3]
        roll, pitch, yaw = puma.pose_vector(q[i], repr="rpy")[3:]
        np.testing.assert_allclose(rz(yaw) @ ry(pitch) @ rx(roll), R, atol=1e-13)
        a, b, g = puma.pose_vector(q[i], repr="zyz")[3:]
        np.testing.assert_allclose(rz(a) @ ry(b) @ rz(g), R, atol=1e-13)
        *axis, angle = puma.pose_vector(q[i], repr="axis-angle")[3:]
        assert 0 <= angle <= math.pi
        np.testing.assert_allclose(rodrigues(axis, angle), R, atol=1e-13)
        r = puma.pose_vector(q[i], repr="rotvec")[3:]
        np.testing.assert_allclose(rodrigues(r / np.linalg.norm(r), np.linalg.norm(r)), R, atol=1e-13)


def test_planar_vector_of_the_two_link_arm():
    m = fwdkin.load("builtin:planar2r")
    q = np.array([[0.3, -0.5], [1.0, 2.0]])
    x = m.pose_vector(q, repr="planar")
    T = m.fk(q)
    np.testing.assert_allclose(x[:, :2], T[:, :2, 3], atol=0)
    np.testing.assert_allclose(x[:, 2], np.arctan2(np.sin(q.sum(1)), np.cos(q.sum(1))), atol=1e-15)
    with pytest.raises(fwdkin.Error, match="planar"):
        fwdkin.load("builtin:puma560").pose_vector([0] * 6, repr="planar")
    with pytest.raises(ValueError, match="unknown representation 'euler'"):
        m.pose_vector([0, 0], repr="euler")


def test_relative_is_inverse_a_times_b(panda):
    lo, hi = panda.limits.T
    q = np.random.default_rng(9).uniform(lo, hi, (20, panda.dof))
    a, b = "panda_link3", "panda_hand_tcp"
    want = np.linalg.inv(panda.fk(q, a)) @ panda.fk(q, b)
    np.testing.assert_allclose(panda.relative(q, a, b), want, atol=1e-14)


def test_positions_are_the_translation_column(panda):
    lo, hi = panda.limits.T
    q = np.random.default_rng(8).uniform(lo, hi, (20, panda.dof))
    np.testing.assert_array_equal(panda.positions(q, frames="all"), panda.fk(q, frames="all")[..., :3, 3])


def finite_difference_jacobian(model, q, frame, h=1e-6):
    n = len(q)
    J = np.zeros((6, n))
    R = model.fk(q, frame)[:3, :3]
    for k in range(n):
        dq = np.zeros(n)
        dq[k] = h
        Tp, Tm = model.fk(q + dq, frame), model.fk(q - dq, frame)
        J[:3, k] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ R.T  # skew(ω)
        J[3:, k] = [W[2, 1], W[0, 2], W[1, 0]]
    return J


@pytest.mark.parametrize("robot", ["panda", "puma"])
def test_jacobian_matches_finite_differences(robot, puma, panda):
    model, frame = (panda, "panda_hand_tcp") if robot == "panda" else (puma, "tool")
    lo, hi = model.limits.T
    qs = np.random.default_rng(3).uniform(np.maximum(lo, -2) + 1e-3, np.minimum(hi, 2) - 1e-3, (5, model.dof))
    J = model.jacobian(qs, frame)
    assert J.shape == (5, 6, model.dof)
    for q, j in zip(qs, J):
        np.testing.assert_allclose(j, finite_difference_jacobian(model, q, frame), atol=1e-8)
        R = model.fk(q, frame)[:3, :3]
        local = model.jacobian(q, frame, reference="frame")
        np.testing.assert_allclose(local[:3], R.T @ j[:3], atol=1e-14)
        np.testing.assert_allclose(local[3:], R.T @ j[3:], atol=1e-14)
    with pytest.raises(ValueError, match="reference"):
        model.jacobian(qs[0], frame, reference="base")


def test_manipulability_is_the_square_root_of_det_j_jt(puma):
    q = np.random.default_rng(6).uniform(-0.7, 0.7, (10, 6))
    J = puma.jacobian(q)
    want = np.sqrt(np.linalg.det(J @ J.transpose(0, 2, 1)))
    np.testing.assert_allclose(puma.manipulability(q), want, rtol=1e-10)
    w = puma.manipulability(q[0], task="position")
    assert isinstance(w, float)
    np.testing.assert_allclose(w, math.sqrt(np.linalg.det(J[0, :3] @ J[0, :3].T)), rtol=1e-10)


def test_planar_two_link_manipulability_is_a1_a2_abs_sin_q2():
    m = fwdkin.load("builtin:planar2r")
    q = np.array([[0.1, 0.3], [0.2, -1.2], [0.0, 0.0]])
    # Siciliano (3.56): w = a1 a2 |sin θ2| with a1 = a2 = 1 (task x, y).
    np.testing.assert_allclose(m.manipulability(q, task="planar-position"), np.abs(np.sin(q[:, 1])), atol=1e-15)
    # The default for a planar chain is its position task, as on the command line.
    np.testing.assert_array_equal(m.manipulability(q), m.manipulability(q, task="planar-position"))


# ---- whole-model tools -----------------------------------------------------------


def test_workspace_of_the_two_link_arm_is_a_disc():
    m = fwdkin.load("builtin:planar2r")
    r = m.workspace(samples=200_000, ranges={"q1": (-math.pi, math.pi), "q2": (-math.pi, math.pi)}, seed=1)
    assert r["volume"] is None
    # a1 = a2 = 1 m, both joints all the way round: a disc of radius 2.
    assert abs(r["area"] - 4 * math.pi) < max(3 * r["error"], 0.02 * 4 * math.pi)
    np.testing.assert_allclose(np.abs(r["normal"]), [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(r["reach"], 2.0, atol=1e-3)
    assert r["bbox"].shape == (2, 3)
    r = m.workspace(samples=5000, method="sobol", return_points=True, ranges={"q1": (-1, 1), "q2": (-1, 1)})
    pts = r["points"]
    assert pts.shape == (5000, 3)
    assert (np.linalg.norm(pts, axis=1) <= 2 + 1e-12).all()
    with pytest.raises(fwdkin.Error, match="unknown"):
        m.workspace(method="monte-carlo")


def test_cartesian_workspace_volume_is_the_box_of_its_limits():
    m = fwdkin.load("builtin:cartesian")
    lim = m.limits
    box = np.prod(lim[:, 1] - lim[:, 0])
    r = m.workspace(samples=100_000, method="sobol")
    assert abs(r["volume"] - box) <= max(3 * r["error"], 0.05 * box), (r["volume"], box)


def test_symbolic_python_code_computes_the_same_pose(puma):
    code = puma.symbolic(format="python", name="puma_fk")
    ns = {}
    exec(code, ns)
    q = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6]
    np.testing.assert_allclose(np.array(ns["puma_fk"](q)), puma.fk(q), atol=1e-12)
    assert "c1" in puma.symbolic() and "\\" in puma.symbolic(format="latex")
    assert "fn fk" in puma.symbolic(format="rust")
    with pytest.raises(fwdkin.Error, match="format"):
        puma.symbolic(format="fortran")
    with pytest.raises(ValueError, match="identifier"):
        puma.symbolic(format="c", name="1x")


@pytest.mark.parametrize("to", ["dh", "mdh", "poe", "ets"])
def test_convert_writes_a_model_file_that_loads_back_the_same(to, puma, tmp_path):
    path = tmp_path / f"puma-{to}.toml"
    path.write_text(puma.convert(to))
    back = fwdkin.load(path)
    q = np.random.default_rng(2).uniform(-0.7, 0.7, (10, 6))
    np.testing.assert_allclose(back.fk(q), puma.fk(q), atol=1e-9)
    assert "DH" in puma.convert("dh", format="text") or "θ" in puma.convert("dh", format="text")


def test_convert_to_urdf_keeps_every_link(panda):
    back = fwdkin.Model.from_urdf_string(panda.convert("urdf"))
    lo, hi = panda.limits.T
    q = np.random.default_rng(2).uniform(lo, hi, (10, panda.dof))
    links = panda.links
    np.testing.assert_allclose(back.fk(q, frames=links), panda.fk(q, frames=links), atol=1e-12)
    with pytest.raises(fwdkin.Error):
        panda.convert("urdf", format="text")


def test_analyze_counts_mobility_and_redundancy(puma, panda):
    a = puma.analyze()
    assert (a["n"], a["m"], a["redundant"], a["jacobian_rank"]) == (6, 6, False, 6)
    b = panda.analyze(frame="panda_hand_tcp")
    assert (b["n"], b["m"], b["redundant"], b["degree_of_redundancy"]) == (7, 6, True, 1)
    c = fwdkin.load("builtin:planar3r").analyze(task="planar-position")
    assert (c["n"], c["m"], c["redundant"]) == (3, 2, True)


