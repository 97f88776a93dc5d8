"""Batches: equal to one configuration at a time, independent of the thread
count, and computed with the GIL released."""

import threading
import time

import numpy as np
import pytest

import fwdkin
from conftest import ROBOTS


@pytest.fixture(scope="module")
def panda():
    return fwdkin.load(ROBOTS / "panda.urdf")


@pytest.fixture(scope="module")
def qs(panda):
    lo, hi = panda.limits.T
    return np.random.default_rng(11).uniform(lo, hi, (1000, panda.dof))


def test_batch_equals_one_configuration_at_a_time(panda, qs):
    F = "panda_hand_tcp"
    T = panda.fk(qs, F)
    P = panda.positions(qs, frames="all")
    X = panda.pose_vector(qs, F, repr="rpy")
    R = panda.relative(qs, "panda_link0", "panda_leftfinger")
    J = panda.jacobian(qs, F)
    W = panda.manipulability(qs, F)
    for i in range(0, len(qs), 37):
        np.testing.assert_allclose(T[i], panda.fk(qs[i], F), rtol=0, atol=1e-12)
        np.testing.assert_allclose(P[i], panda.positions(qs[i], frames="all"), rtol=0, atol=1e-12)
        np.testing.assert_allclose(X[i], panda.pose_vector(qs[i], F, repr="rpy"), rtol=0, atol=1e-12)
        np.testing.assert_allclose(R[i], panda.relative(qs[i], "panda_link0", "panda_leftfinger"), atol=1e-12)
        np.testing.assert_array_equal(J[i], panda.jacobian(qs[i], F))
        assert W[i] == panda.manipulability(qs[i], F)


def test_all_frames_follow_model_frames_order(panda, qs):
    A = panda.fk(qs[:5], frames="all")
    assert A.shape == (5, len(panda.frames), 4, 4)
    for k, name in enumerate(panda.frames):
        np.testing.assert_allclose(A[:, k], panda.fk(qs[:5], name), rtol=0, atol=1e-12)
    ee = panda.fk(qs[:5], frames="ee")
    assert ee.shape == (5, len(panda.end_effectors), 4, 4)


@pytest.mark.parametrize("threads", [1, 2, 3, 8])
def test_results_do_not_depend_on_the_thread_count(panda, threads):
    lo, hi = panda.limits.T
    q = np.random.default_rng(5).uniform(lo, hi, (20_000, panda.dof))
    base = panda.fk(q, frames="all", threads=1)
    np.testing.assert_array_equal(panda.fk(q, frames="all", threads=threads), base)
    np.testing.assert_array_equal(panda.fk(q, frames="all"), base)
    np.testing.assert_array_equal(
        panda.jacobian(q[:3000], "panda_hand_tcp", threads=threads),
        panda.jacobian(q[:3000], "panda_hand_tcp", threads=1),
    )


def test_a_batch_releases_the_gil(panda):
    lo, hi = panda.limits.T
    q = np.random.default_rng(2).uniform(lo, hi, (400_000, panda.dof))
    out = np.empty((400_000, len(panda.frames), 4, 4))
    started = threading.Event()

    def work():
        started.set()
        for _ in range(3):
            panda.fk(q, frames="all", out=out, threads=1)

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    ticks = 0
    t0 = time.perf_counter()
    while t.is_alive():
        ticks += 1
        time.sleep(0)
    elapsed = time.perf_counter() - t0
    t.join()
    # With the GIL held for the whole batch this loop could not run while it does.
    assert elapsed > 0.05 and ticks > 100, (elapsed, ticks)


def test_one_configuration_as_a_one_row_batch(panda, qs):
    T1 = panda.fk(qs[:1], "panda_hand_tcp")
    assert T1.shape == (1, 4, 4)
    np.testing.assert_allclose(T1[0], panda.fk(qs[0], "panda_hand_tcp"), rtol=0, atol=1e-12)


def test_the_panda_finger_mimic_follows_in_batches(panda):
    q = np.zeros((2, panda.dof))
    q[:, panda.variables.index("panda_joint4")] = -1.0  # 0 is outside its limits
    q[1, panda.variables.index("panda_finger_joint1")] = 0.03
    rel = panda.relative(q, "panda_leftfinger", "panda_rightfinger")
    # The fingers slide apart symmetrically along the hand's y: 2 × 0.03 m.
    moved = np.linalg.norm(rel[1, :3, 3] - rel[0, :3, 3])
    assert abs(moved - 0.06) < 1e-12
