"""Error and warning messages name this package's keyword arguments, never
the Rust library's option names (LoadOptions::..., DeriveOptions::...)."""

import warnings

import pytest

import fwdkin

HEAD = '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
RUST_NAMES = ("LoadOptions", "DeriveOptions", "Options::", "export::")


def assert_python_words(message):
    for rust in RUST_NAMES:
        assert rust not in message, message


def test_an_undefined_xacro_argument_names_the_xacro_args_keyword(tmp_path):
    path = tmp_path / "robot.urdf.xacro"
    path.write_text(HEAD + '<link name="$(arg nme)"/></robot>')
    with pytest.raises(fwdkin.Error) as e:
        fwdkin.load(str(path))
    message = str(e.value)
    assert "undefined substitution argument 'nme'" in message
    assert "(fwdkin.load(..., xacro_args={NAME: VALUE}))" in message
    assert_python_words(message)
    # The keyword it names is the one that helps.
    m = fwdkin.load(str(path), xacro_args={"nme": "base"})
    assert m.links == ["base"]


def test_a_missing_package_says_where_it_looked_in_python_words(tmp_path, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    path = tmp_path / "robot.urdf.xacro"
    path.write_text(HEAD + '<xacro:include filename="$(find no_such_pkg)/x.xacro"/></robot>')
    with pytest.raises(fwdkin.Error) as e:
        fwdkin.load(str(path))
    message = str(e.value)
    assert "package 'no_such_pkg' not found (searched: " in message
    assert_python_words(message)


def test_symbolic_division_by_a_parameter_names_the_substitute_params_keyword():
    m = fwdkin.Model.from_ets("Rz(q1) Tx(l1 / l2) Rz(q2) Tx(l2)", params={"l1": 1.0, "l2": 0.5})
    with pytest.raises(fwdkin.Error) as e:
        m.symbolic()
    message = str(e.value)
    assert "cannot divide by 'l2'" in message
    assert "symbolic(..., substitute_params=True)" in message
    assert_python_words(message)
    # With the keyword it names, the closed form is made.
    assert "cos" in m.symbolic(substitute_params=True)


def test_an_ill_conditioned_dh_table_names_the_tolerance_keyword():
    # Two revolute axes 1e-8 rad from parallel, 0.5 m apart.
    urdf = """<robot name="two">
<link name="l0"/><link name="l1"/><link name="tool"/>
<joint name="j1" type="continuous"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/></joint>
<joint name="j2" type="continuous"><parent link="l1"/><child link="tool"/>
  <origin xyz="0.5 0 0"/><axis xyz="1e-8 0 1"/></joint>
</robot>"""
    m = fwdkin.Model.from_urdf_string(urdf)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        m.convert("dh")
    messages = [str(w.message) for w in caught]
    named = [t for t in messages if "convert(..., tolerance=...)" in t]
    assert named, messages
    for t in messages:
        assert_python_words(t)


def test_a_ball_joint_written_as_urdf_names_no_rust_module(tmp_path):
    path = tmp_path / "ball.xml"
    path.write_text(
        '<mujoco><worldbody><body name="arm"><joint name="shoulder" type="ball"/>'
        '<body name="hand" pos="0 0.3 0"/></body></worldbody></mujoco>'
    )
    m = fwdkin.load(str(path))
    with pytest.raises(fwdkin.Error) as e:
        m.convert("urdf")
    message = str(e.value)
    assert "joint 'shoulder' is a ball joint" in message
    assert "convert(to='urdf') cannot write it" in message
    assert_python_words(message)
