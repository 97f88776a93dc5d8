"""Every way joint values arrive from Python, and every way they can be wrong."""

import warnings

import numpy as np
import pytest

import fwdkin


@pytest.fixture(scope="module")
def puma():
    return fwdkin.load("builtin:puma560")


@pytest.fixture(scope="module")
def qs():
    # Inside the Puma's limits (the tightest is q2 in [-0.785, 3.93]).
    return np.random.default_rng(7).uniform(-0.7, 0.7, (12, 6))


def test_a_list_a_tuple_ints_and_an_array_give_the_same_pose(puma):
    want = puma.fk(np.zeros(6))
    for q in ([0] * 6, (0.0,) * 6, np.zeros(6, dtype=np.int64), [0.0] * 6):
        np.testing.assert_array_equal(puma.fk(q), want)


def test_float32_input_is_read_as_its_float64_values(puma, qs):
    q32 = qs.astype(np.float32)
    np.testing.assert_array_equal(puma.fk(q32), puma.fk(q32.astype(np.float64)))
    np.testing.assert_array_equal(puma.fk(q32[0]), puma.fk(q32[0].astype(np.float64)))


def test_fortran_order_reads_by_index_not_by_memory(puma, qs):
    f = np.asfortranarray(qs)
    assert not f.flags.c_contiguous
    np.testing.assert_array_equal(puma.fk(f), puma.fk(qs))


def test_strided_views_read_the_viewed_elements(puma):
    big = np.random.default_rng(3).uniform(-0.7, 0.7, (30, 12))
    view = big[::3, ::2]  # (10, 6), strided in both axes
    assert not view.flags.c_contiguous
    np.testing.assert_array_equal(puma.fk(view), puma.fk(np.ascontiguousarray(view)))
    col = big[:6, 5]  # one configuration with a stride
    np.testing.assert_array_equal(puma.fk(col), puma.fk(col.copy()))


def test_nested_lists_as_a_batch(puma, qs):
    np.testing.assert_array_equal(puma.fk(qs.tolist()), puma.fk(qs))


def test_big_endian_input(puma, qs):
    np.testing.assert_array_equal(puma.fk(qs.astype(">f8")), puma.fk(qs))


def test_dict_sets_named_joints_and_leaves_the_rest_at_zero(puma):
    q = np.zeros(6)
    q[1] = 0.4
    np.testing.assert_array_equal(puma.fk({"q2": 0.4}), puma.fk(q))
    with pytest.raises(fwdkin.Error, match="q9"):
        puma.fk({"q9": 1.0})


def test_any_batch_shape(puma, qs):
    q = qs.reshape(3, 4, 6)
    T = puma.fk(q)
    assert T.shape == (3, 4, 4, 4)
    np.testing.assert_array_equal(T.reshape(12, 4, 4), puma.fk(qs))
    assert puma.fk(np.zeros((0, 6))).shape == (0, 4, 4)


@pytest.mark.parametrize("shape", [(5,), (7,), (3, 5), (2, 3, 7), ()])
def test_a_wrong_shape_names_the_expected_one(puma, shape):
    with pytest.raises(ValueError, match=r"expected shape \(6,\) or \(\.\.\., 6\)"):
        puma.fk(np.zeros(shape))


def test_text_is_not_a_configuration(puma):
    with pytest.raises(ValueError, match="not an array of numbers"):
        puma.fk(["a"] * 6)
    with pytest.raises(ValueError):
        puma.fk(None)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_values_name_the_row_and_joint(puma, qs, bad):
    q = qs.copy()
    q[7, 3] = bad
    with pytest.raises(fwdkin.Error, match=r"q\[7\]: joint q4: value .* is not finite"):
        puma.fk(q)
    q3 = q.reshape(3, 4, 6)
    with pytest.raises(fwdkin.Error, match=r"q\[1, 3\]: joint q4"):
        puma.positions(q3)
    with pytest.raises(fwdkin.Error, match=r"^joint q4: value .* is not finite"):
        puma.jacobian(q[7])


def test_non_finite_is_a_value_error(puma):
    with pytest.raises(ValueError):
        puma.fk([np.nan] + [0] * 5)


def test_out_of_limits_warns_per_joint_with_the_first_row(puma, qs):
    q = qs.copy()
    q[4, 1] = -2.0  # q2 lower limit is -45°
    q[9, 1] = -3.0
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        T = puma.fk(q)
    assert T.shape == (12, 4, 4)
    messages = [str(x.message) for x in w if issubclass(x.category, fwdkin.LimitWarning)]
    assert len(messages) == 1, messages
    assert "q[4]: joint q2: value -2 is outside its limits" in messages[0]
    assert "(2 configurations in all)" in messages[0]


def test_strict_turns_limits_into_an_error(puma):
    with pytest.raises(fwdkin.Error, match=r"joint q2: value -2 is outside its limits .*strict=True"):
        puma.fk([0, -2.0, 0, 0, 0, 0], strict=True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        puma.fk(np.zeros(6), strict=True)  # within limits: no warning, no error


def test_results_are_new_c_contiguous_float64(puma, qs):
    for r in (puma.fk(qs), puma.fk(qs[0]), puma.positions(qs), puma.jacobian(qs), puma.pose_vector(qs)):
        assert r.dtype == np.float64 and r.flags.c_contiguous and r.flags.owndata
    a, b = puma.fk(qs[0]), puma.fk(qs[0])
    assert a is not b and not np.shares_memory(a, b)


def test_out_is_filled_and_returned(puma, qs):
    out = np.full((12, 4, 4), np.nan)
    r = puma.fk(qs, out=out)
    assert r is out
    np.testing.assert_array_equal(out, puma.fk(qs))
    one = np.empty((4, 4))
    assert puma.fk(qs[0], out=one) is one
    np.testing.assert_array_equal(one, puma.fk(qs[0]))
    jac = np.empty((12, 6, 6))
    assert puma.jacobian(qs, out=jac) is jac
    np.testing.assert_array_equal(jac, puma.jacobian(qs))


@pytest.mark.parametrize(
    "out, match",
    [
        (np.empty((12, 4, 3)), r"expected shape \(12, 4, 4\), got \(12, 4, 3\)"),
        (np.empty((12, 4, 4), dtype=np.float32), "float64"),
        (np.empty((12, 4, 4), order="F"), "C-contiguous"),
        (np.empty((12, 4, 8))[:, :, ::2], "C-contiguous"),
        ([[0.0] * 4] * 4, "float64 numpy array"),
    ],
)
def test_a_wrong_out_is_a_value_error(puma, qs, out, match):
    with pytest.raises(ValueError, match=match):
        puma.fk(qs, out=out)


def test_a_read_only_out_is_refused(puma, qs):
    out = np.empty((12, 4, 4))
    out.flags.writeable = False
    with pytest.raises(ValueError, match="cannot write"):
        puma.fk(qs, out=out)


def test_an_impossible_batch_is_a_memory_error_not_a_crash(puma):
    # A stride-0 view of 6·10^12 values: the C-order copy cannot be made.
    q = np.broadcast_to(np.zeros(6), (10**12, 6))
    with pytest.raises(MemoryError):
        puma.fk(q)


def test_threads_must_be_positive(puma, qs):
    with pytest.raises(ValueError, match="threads"):
        puma.fk(qs, threads=0)
