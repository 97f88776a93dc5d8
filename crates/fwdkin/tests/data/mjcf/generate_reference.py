#!/usr/bin/env python3
"""Reference poses for fwdkin's MJCF reader, computed by MuJoCo itself.

    python3 -m venv /tmp/mjvenv && /tmp/mjvenv/bin/pip install mujoco numpy
    /tmp/mjvenv/bin/python generate_reference.py            # models -> reference/*.json
    /tmp/mjvenv/bin/python generate_reference.py --exports DIR
        # DIR holds fwdkin's MJCF exports NAME.xml with NAME.q.json ({"q": [qpos, ...],
        # "q_model": [fwdkin q, ...]}), written by
        # FWDKIN_WRITE_MJCF_EXPORTS=DIR cargo test -p fwdkin --test mjcf_export;
        # mesh geoms are dropped (no mesh files); writes exports/NAME.json with MuJoCo's poses
        # of every body and site at those q (the round trip through MuJoCo's loader).

Each JSON file: {"model", "mujoco" (version), "nq", "samples": [{"qpos": [...],
"frames": {FRAME: [16 numbers, world_T_frame row-major 4x4]}}]}. FRAME is the
name fwdkin gives the body, site or camera: the MuJoCo name when no other body, site
or camera has it, else "body:NAME" / "site:NAME" / "camera:NAME"; unnamed ones "body_ID" /
"site_ID" / "camera_ID" with MuJoCo's id. The tests need no MuJoCo.
"""
import json, os, re, sys
from collections import Counter
import numpy as np
import mujoco

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = ["panda", "ur5e", "leap_hand", "go1", "humanoid", "humanoid_welded", "features", "orientations", "include_main", "include_dirs", "humanoid_ball"]
SAMPLES = 8


def frame_names(m):
    names = Counter()
    for kind, n in (("body", m.nbody), ("site", m.nsite), ("camera", m.ncam)):
        for i in range(n):
            nm = getattr(m, kind)(i).name
            if nm:
                names[nm] += 1
    out = {}
    for kind, n in (("body", m.nbody), ("site", m.nsite), ("camera", m.ncam)):
        for i in range(n):
            nm = getattr(m, kind)(i).name
            if kind == "camera" and m.cam_mode[i] != mujoco.mjtCamLight.mjCAMLIGHT_FIXED:
                continue  # tracking cameras are not fixed to their body
            if not nm:
                out[(kind, i)] = f"{kind}_{i}"
            elif names[nm] == 1:
                out[(kind, i)] = nm
            else:
                out[(kind, i)] = f"{kind}:{nm}"
    return out


def random_qpos(m, rng):
    q = np.zeros(m.nq)
    for j in range(m.njnt):
        a = m.jnt_qposadr[j]
        t = m.jnt_type[j]
        if t == mujoco.mjtJoint.mjJNT_FREE:
            quat = rng.normal(size=4)
            q[a:a + 7] = np.concatenate([rng.uniform(-1, 1, 3), quat / np.linalg.norm(quat)])
        elif t == mujoco.mjtJoint.mjJNT_BALL:
            quat = rng.normal(size=4)
            q[a:a + 4] = quat / np.linalg.norm(quat)
        else:
            lo, hi = (m.jnt_range[j] if m.jnt_limited[j] else
                      ((-np.pi, np.pi) if t == mujoco.mjtJoint.mjJNT_HINGE else (-1.0, 1.0)))
            q[a] = rng.uniform(lo, hi)
    return q


def poses(m, d, names):
    mujoco.mj_kinematics(m, d)
    mujoco.mj_camlight(m, d)  # camera poses (after the kinematics)
    out = {}
    for (kind, i), name in names.items():
        pos = {"body": d.xpos, "site": d.site_xpos, "camera": d.cam_xpos}[kind][i]
        mat = {"body": d.xmat, "site": d.site_xmat, "camera": d.cam_xmat}[kind][i].reshape(3, 3)
        t = np.eye(4)
        t[:3, :3] = mat
        t[:3, 3] = pos
        out[name] = [float(v) for v in t.reshape(16)]
    return out


def record(m, qs):
    d = mujoco.MjData(m)
    names = frame_names(m)
    samples = []
    for q in qs:
        d.qpos[:] = q
        samples.append({"qpos": [float(v) for v in q], "frames": poses(m, d, names)})
    return {"mujoco": mujoco.__version__, "nq": int(m.nq), "samples": samples}


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--exports":
        src = sys.argv[2]
        os.makedirs(os.path.join(HERE, "exports"), exist_ok=True)
        for f in sorted(os.listdir(src)):
            if not f.endswith(".xml"):
                continue
            stem = f[:-4]
            xml = open(os.path.join(src, f)).read()
            # The mesh files (package:// paths) are not here: drop mesh geoms
            # and assets, which do not change the kinematics.
            xml = re.sub(r'<geom[^>]*type="mesh"[^>]*/>', "", xml)
            xml = re.sub(r"<asset>.*?</asset>", "", xml, flags=re.S)
            m = mujoco.MjModel.from_xml_string(xml)
            qj = json.load(open(os.path.join(src, stem + ".q.json")))
            rec = record(m, qj["q"])
            for s, qm in zip(rec["samples"], qj["q_model"]):
                s["q_model"] = qm
            rec["model"] = f
            with open(os.path.join(HERE, "exports", stem + ".json"), "w") as fh:
                json.dump(rec, fh, indent=0)
            print("export", stem, "ok")
        return
    rng = np.random.default_rng(20261216)
    os.makedirs(os.path.join(HERE, "reference"), exist_ok=True)
    for name in MODELS:
        m = mujoco.MjModel.from_xml_path(os.path.join(HERE, name + ".xml"))
        qs = [m.qpos0.copy()] + [random_qpos(m, rng) for _ in range(SAMPLES)]
        rec = record(m, qs)
        rec["model"] = name + ".xml"
        with open(os.path.join(HERE, "reference", name + ".json"), "w") as fh:
            json.dump(rec, fh, indent=0)
        print(name, "nq", m.nq, "frames", len(rec["samples"][0]["frames"]))


if __name__ == "__main__":
    main()
