"""Ball and free joints from Python: q has nq numbers, Jacobians nv columns."""

import math

import numpy as np

import fwdkin

# A free root and a ball joint: nq = 7 + 4 + 1 = 12, nv = 6 + 3 + 1 = 10.
MJCF = """<mujoco><worldbody>
<body name="torso" pos="0 0 1"><freejoint name="root"/>
  <body name="arm" pos="0 0.2 0"><joint name="shoulder" type="ball"/>
    <body name="forearm" pos="0 0.3 0"><joint name="elbow" axis="0 0 1"/>
      <site name="hand" pos="0 0.25 0"/></body></body></body>
</worldbody></mujoco>"""


def model(tmp_path):
    path = tmp_path / "ball.xml"
    path.write_text(MJCF)
    return fwdkin.load(str(path))


def test_q_is_qpos_and_jacobians_have_a_column_per_velocity_dof(tmp_path):
    m = model(tmp_path)
    assert m.dof == 12
    h = math.pi / 4
    # Torso at (1, 2, 3) (the free joint's qpos; the body's pos is only qpos0),
    # the shoulder 0.2 m along y, turned 90° about z: the hand, 0.55 m along
    # the arm's y, swings to −x.
    q = [1, 2, 3, 1, 0, 0, 0, math.cos(h), 0, 0, math.sin(h), 0]
    T = m.fk(q, frame="hand")
    assert np.allclose(T[:3, 3], [1 - 0.55, 2.2, 3], atol=1e-12)
    J = m.jacobian(q, frame="hand")
    assert J.shape == (6, 10)
    # The free joint's linear columns are the world axes.
    assert np.allclose(J[:3, :3], np.eye(3), atol=1e-15)
    # A batch of configurations: (n, 6, nv).
    Js = m.jacobian(np.array([q, q, q], dtype=float), frame="hand")
    assert Js.shape == (3, 6, 10)
    assert np.allclose(Js[1], J)
