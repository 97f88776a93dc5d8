#!/usr/bin/env python3
"""Writes humanoid32.urdf: a synthetic humanoid-size tree for benchmarks.

32 revolute joints (waist 3, neck 3, two 7-DOF arms, two 6-DOF legs), axis-aligned
as in real humanoids, and fixed links (sensors, finger phalanges, foot contacts)
for 120 links in all. Deterministic: run it again and the file is the same.
"""
import math

links, joints = ["base_link"], []


def joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, lim=2.5):
    links.append(child)
    j = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    j += '    <origin xyz="%s" rpy="%s"/>\n' % (" ".join(repr(round(v, 4)) for v in xyz), " ".join(repr(round(v, 4)) for v in rpy))
    if axis:
        j += '    <axis xyz="%s"/>\n    <limit lower="%r" upper="%r" effort="100" velocity="5"/>\n' % (" ".join(str(a) for a in axis), -lim, lim)
    joints.append(j + "  </joint>\n")


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)


def chain(prefix, parent, spec):
    """spec: (joint suffix, axis, xyz offset from the previous link)."""
    for suffix, axis, xyz in spec:
        child = f"{prefix}_{suffix}_link"
        joint(f"{prefix}_{suffix}", "revolute", parent, child, xyz, axis=axis)
        # One fixed marker per moving link (a sensor or mounting frame).
        joint(f"{prefix}_{suffix}_marker_joint", "fixed", child, f"{prefix}_{suffix}_marker", (0.01, 0.0, 0.02))
        parent = child
    return parent


torso = chain("waist", "base_link", [("yaw", Z, (0, 0, 0.1)), ("roll", X, (0, 0, 0.05)), ("pitch", Y, (0, 0, 0.05))])
head = chain("neck", torso, [("yaw", Z, (0, 0, 0.35)), ("roll", X, (0, 0, 0.03)), ("pitch", Y, (0, 0, 0.03))])
for cam, y in (("left_camera", 0.03), ("right_camera", -0.03)):
    joint(f"{cam}_joint", "fixed", head, cam, (0.08, y, 0.06), rpy=(-math.pi / 2, 0, -math.pi / 2))
joint("head_imu_joint", "fixed", head, "head_imu", (0, 0, 0.1))
for i in range(11):
    joint(f"torso_mount{i}_joint", "fixed", torso, f"torso_mount{i}", (0.1 * math.cos(i), 0.1 * math.sin(i), 0.2))
for side, s in (("left", 1), ("right", -1)):
    hand = chain(f"{side}_arm", torso, [
        ("shoulder_pitch", Y, (0, s * 0.2, 0.3)), ("shoulder_roll", X, (0, s * 0.05, 0)),
        ("shoulder_yaw", Z, (0, 0, -0.1)), ("elbow", Y, (0.02, 0, -0.2)),
        ("wrist_yaw", Z, (0, 0, -0.1)), ("wrist_pitch", Y, (0, 0, -0.1)), ("wrist_roll", X, (0, 0, -0.05))])
    for f in range(5):
        parent = hand
        for k in range(3):
            child = f"{side}_finger{f}_phalanx{k}"
            joint(f"{child}_joint", "fixed", parent, child,
                  (0.02 if k else 0.01 * (f - 2), s * 0.01 * (f - 2) if k == 0 else 0, -0.03), rpy=(0, 0.1 * k, 0))
            parent = child
    foot = chain(f"{side}_leg", "base_link", [
        ("hip_yaw", Z, (0, s * 0.1, -0.1)), ("hip_roll", X, (0, 0, -0.05)), ("hip_pitch", Y, (0, 0, -0.05)),
        ("knee", Y, (0, 0, -0.4)), ("ankle_pitch", Y, (0, 0, -0.4)), ("ankle_roll", X, (0, 0, -0.05))])
    for k, (x, y) in enumerate(((0.1, 0.05), (0.1, -0.05), (-0.05, 0.05), (-0.05, -0.05))):
        joint(f"{side}_sole{k}_joint", "fixed", foot, f"{side}_sole{k}", (x, y, -0.08))
    joint(f"{side}_foot_ft_joint", "fixed", foot, f"{side}_foot_ft", (0, 0, -0.03))
joint("base_imu_joint", "fixed", "base_link", "base_imu", (0, 0, 0.02))
assert len(links) == 120, "120 links"
assert sum('type="revolute"' in j for j in joints) == 32, "32 DOF"
with open("humanoid32.urdf", "w") as f:
    f.write('<?xml version="1.0"?>\n<!-- Synthetic 32-DOF humanoid for benchmarks: make_humanoid32.py -->\n<robot name="humanoid32">\n')
    for l in links:
        f.write(f'  <link name="{l}"/>\n')
    f.write("".join(joints))
    f.write("</robot>\n")
print(len(links), "links,", len(joints), "joints")
