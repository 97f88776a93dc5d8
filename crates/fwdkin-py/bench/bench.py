"""Benchmark: fwdkin from Python against Pinocchio's Python bindings and a
vectorised numpy DH implementation, on the Franka Panda, in one run.

Not a test, and not run by CI. Pinocchio goes into a scratch virtual
environment of its own, never the CI one:

    python3 -m venv /tmp/fwdkin-bench
    /tmp/fwdkin-bench/bin/pip install pin numpy ./crates/fwdkin-py
    /tmp/fwdkin-bench/bin/python crates/fwdkin-py/bench/bench.py

Options: --configs N (default 10**6), --quick (10**5, fewer repeats).
Every comparison first checks that both sides compute the same numbers.
Times are the best of a few repeats (wall clock, time.perf_counter).
"""

import argparse
import os
import pathlib
import platform
import subprocess
import time
import timeit
import warnings

import numpy as np

import fwdkin

HERE = pathlib.Path(__file__).resolve().parent
DATA = HERE.parent / "tests" / "data"
URDF = DATA / "robots" / "panda.urdf"
EE = "panda_hand_tcp"


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def per_call_ns(f, number):
    return min(timeit.repeat(f, number=number, repeat=5)) / number * 1e9


def machine():
    cpu = platform.processor() or "?"
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                cpu = line.split(":", 1)[1].strip()
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?",) * 3
    return f"{cpu}, {os.cpu_count()} logical CPUs, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"


def numpy_mdh(table, tool, q):
    """Vectorised modified-DH FK (Craig): T = Π Rx(α) Tx(a) Rz(θ+q) Tz(d) · tool, for (N, n) q."""
    n_cfg = q.shape[0]
    T = np.broadcast_to(np.eye(4), (n_cfg, 4, 4)).copy()
    for j, (theta, d, a, alpha) in enumerate(table):
        th = theta + q[:, j]
        ct, st = np.cos(th), np.sin(th)
        ca, sa = np.cos(alpha), np.sin(alpha)
        A = np.zeros((n_cfg, 4, 4))
        A[:, 0, 0], A[:, 0, 1], A[:, 0, 3] = ct, -st, a
        A[:, 1, 0], A[:, 1, 1], A[:, 1, 2], A[:, 1, 3] = st * ca, ct * ca, -sa, -sa * d
        A[:, 2, 0], A[:, 2, 1], A[:, 2, 2], A[:, 2, 3] = st * sa, ct * sa, ca, ca * d
        A[:, 3, 3] = 1.0
        T = T @ A
    return T @ tool


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--configs", type=int, default=10**6)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    N = 10**5 if args.quick else args.configs
    repeat = 2 if args.quick else 3
    import pinocchio as pin

    warnings.simplefilter("ignore", fwdkin.LimitWarning)
    print(f"machine: {machine()}")
    print(f"fwdkin {fwdkin.__version__}, pinocchio {pin.__version__}, numpy {np.__version__}, Python {platform.python_version()}")

    fk = fwdkin.load(URDF)
    pm = pin.buildModelFromUrdf(str(URDF))
    pd = pm.createData()
    fid = pm.getFrameId(EE)
    lo, hi = fk.limits.T
    Q = np.random.default_rng(0).uniform(lo, hi, (N, fk.dof))

    # fwdkin's q (8 variables) to Pinocchio's (the mimic finger is a joint of its own there).
    cols = []
    for name in pm.names[1:]:
        cols.append(fk.variables.index(name) if name in fk.variables else fk.variables.index("panda_finger_joint1"))
    cols = np.array(cols)
    assert pm.nq == len(cols), (pm.nq, list(pm.names))
    QP = np.ascontiguousarray(Q[:, cols])

    # Agreement first.
    n_check = 200
    Tf = fk.fk(Q[:n_check], EE)
    Jf = fk.jacobian(Q[:n_check], EE)
    err_T = err_J = 0.0
    for i in range(n_check):
        pin.framesForwardKinematics(pm, pd, QP[i])
        err_T = max(err_T, np.abs(pd.oMf[fid].homogeneous - Tf[i]).max())
        Jp = pin.computeFrameJacobian(pm, pd, QP[i], fid, pin.LOCAL_WORLD_ALIGNED)
        # Pinocchio's columns per its joints; the finger columns (mimic in fwdkin) add up.
        Jm = np.zeros((6, fk.dof))
        for k, c in enumerate(cols):
            Jm[:, c] += Jp[:, pm.joints[k + 1].idx_v]
        err_J = max(err_J, np.abs(Jm - Jf[i]).max())
    print(f"agreement with Pinocchio over {n_check} configurations: pose {err_T:.1e}, Jacobian {err_J:.1e}")

    rows = []

    def row(what, ours, theirs, other):
        rows.append((what, ours, theirs, other))

    # 1. Batch FK, end-effector pose.
    out = np.empty((N, 4, 4))
    t_ee = best(lambda: fk.fk(Q, EE, out=out), repeat)
    t_ee_new = best(lambda: fk.fk(Q, EE), repeat)
    n_pin = min(N, 10**5)

    def pin_loop_ee():
        for q in QP[:n_pin]:
            pin.framesForwardKinematics(pm, pd, q)
            pd.oMf[fid].homogeneous

    t_pin_ee = best(pin_loop_ee, 1) * N / n_pin
    row(f"{N:.0e} EE poses (out=)", t_ee, t_pin_ee, "Pinocchio loop")
    row(f"{N:.0e} EE poses (new array)", t_ee_new, t_pin_ee, "Pinocchio loop")

    # 2. Batch FK, all frames (chunks of 10^5 into one reused buffer: 10^6 × 13 poses are 1.7 GB).
    chunk = min(N, 10**5)
    nf = len(fk.frames)
    buf = np.empty((chunk, nf, 4, 4))

    def ours_all():
        for s in range(0, N, chunk):
            fk.fk(Q[s : s + chunk], frames="all", out=buf)

    t_all = best(ours_all, repeat)
    fids = [pm.getFrameId(f) for f in fk.frames]

    def pin_loop_all():
        for q in QP[:n_pin]:
            pin.framesForwardKinematics(pm, pd, q)
            for f in fids:
                pd.oMf[f].homogeneous

    t_pin_all = best(pin_loop_all, 1) * N / n_pin
    row(f"{N:.0e} × all {nf} frames", t_all, t_pin_all, "Pinocchio loop")

    # 3. Vectorised numpy DH (Panda, modified DH as Robotics Toolbox has it) against fwdkin's DH model.
    import json

    ref = json.loads((DATA / "reference" / "dh" / "panda.json").read_text())
    table = [(l["theta"], l["d"], l["a"], l["alpha"]) for l in ref["links"]]
    tool = np.array(ref["tool"])
    dh = fwdkin.Model.from_dh(table, modified=True, tool=tool)
    Qd = np.ascontiguousarray(Q[:, :7])
    assert np.abs(numpy_mdh(table, tool, Qd[:1000]) - dh.fk(Qd[:1000])).max() < 1e-12
    outd = np.empty((N, 4, 4))
    t_dh = best(lambda: dh.fk(Qd, out=outd), repeat)
    n_np = min(N, 2 * 10**5)
    t_np = best(lambda: numpy_mdh(table, tool, Qd[:n_np]), repeat) * N / n_np
    row(f"{N:.0e} DH EE poses", t_dh, t_np, "numpy vectorised DH")

    # 4. Batched Jacobian.
    n_jac = min(N, 10**5)
    outj = np.empty((n_jac, 6, fk.dof))
    t_jac = best(lambda: fk.jacobian(Q[:n_jac], EE, out=outj), repeat)
    n_pj = min(n_jac, 2 * 10**4)

    def pin_loop_jac():
        for q in QP[:n_pj]:
            pin.computeFrameJacobian(pm, pd, q, fid, pin.LOCAL_WORLD_ALIGNED)

    t_pin_jac = best(pin_loop_jac, 1) * n_jac / n_pj
    row(f"{n_jac:.0e} Jacobians (6×8)", t_jac, t_pin_jac, "Pinocchio loop")

    # 5. Single calls, per call.
    q1, qp1 = Q[0].copy(), QP[0].copy()
    o44 = np.empty((4, 4))
    number = 20000 if args.quick else 100000
    s_ours = per_call_ns(lambda: fk.fk(q1, EE), number)
    s_ours_out = per_call_ns(lambda: fk.fk(q1, EE, out=o44), number)

    def pin_one():
        pin.framesForwardKinematics(pm, pd, qp1)
        return pd.oMf[fid].homogeneous

    s_pin = per_call_ns(pin_one, number)
    s_pin_fk_only = per_call_ns(lambda: pin.framesForwardKinematics(pm, pd, qp1), number)
    s_jac = per_call_ns(lambda: fk.jacobian(q1, EE), number)
    s_pin_jac = per_call_ns(lambda: pin.computeFrameJacobian(pm, pd, qp1, fid, pin.LOCAL_WORLD_ALIGNED), number)

    print()
    print(f"{'workload':32} {'fwdkin':>11} {'other':>11} {'ratio':>7}  other is")
    for what, ours, theirs, other in rows:
        print(f"{what:32} {ours * 1e3:8.1f} ms {theirs * 1e3:8.0f} ms {theirs / ours:6.1f}×  {other}")
    print(f"{'one fk(q) → (4, 4)':32} {s_ours:8.0f} ns {s_pin:8.0f} ns {s_pin / s_ours:6.2f}×  framesForwardKinematics + oMf[i].homogeneous")
    print(f"{'one fk(q, out=) → (4, 4)':32} {s_ours_out:8.0f} ns {s_pin:8.0f} ns {s_pin / s_ours_out:6.2f}×  same")
    print(f"{'(framesForwardKinematics alone)':32} {'':11} {s_pin_fk_only:8.0f} ns")
    print(f"{'one jacobian(q) → (6, 8)':32} {s_jac:8.0f} ns {s_pin_jac:8.0f} ns {s_pin_jac / s_jac:6.2f}×  computeFrameJacobian")
    print()
    print(f"configurations/s, fwdkin batch EE (out=): {N / t_ee / 1e6:.1f} M; Pinocchio loop: {N / t_pin_ee / 1e6:.2f} M")
    print(f"Pinocchio loops timed over {n_pin} configurations and scaled to {N}; numpy DH over {n_np}.")
    print(f"machine after the run: {machine()}")


if __name__ == "__main__":
    main()
