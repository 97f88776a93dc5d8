#!/usr/bin/env python3
"""Writes the viewer test meshes: one cube of side 1 (scaled in the URDF) per format.

Run from this folder: python3 make_meshes.py. Output in viewer_test/meshes/.
"""
import struct

V = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
# Two counter-clockwise (seen from outside) triangles per face, 0-based vertex indices.
F = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
     (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]


def normal(t):
    a, b, c = (V[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    s = sum(x * x for x in n) ** 0.5
    return [x / s for x in n]


out = "viewer_test/meshes/"
with open(out + "cube_binary.stl", "wb") as f:
    f.write(b"fwdkin viewer test cube, binary STL".ljust(80, b" "))
    f.write(struct.pack("<I", len(F)))
    for t in F:
        f.write(struct.pack("<3f", *normal(t)))
        for i in t:
            f.write(struct.pack("<3f", *V[i]))
        f.write(b"\0\0")
with open(out + "cube_ascii.stl", "w") as f:
    f.write("solid cube\n")
    for t in F:
        f.write("  facet normal %g %g %g\n    outer loop\n" % tuple(normal(t)))
        for i in t:
            f.write("      vertex %g %g %g\n" % V[i])
        f.write("    endloop\n  endfacet\n")
    f.write("endsolid cube\n")
with open(out + "cube.obj", "w") as f:
    f.write("# fwdkin viewer test cube\n")
    for v in V:
        f.write("v %g %g %g\n" % v)
    for t in F:
        f.write("f %d %d %d\n" % tuple(i + 1 for i in t))
positions = " ".join("%g %g %g" % v for v in V)
indices = " ".join(str(i) for t in F for i in t)
with open(out + "cube.dae", "w") as f:
    f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_effects>
    <effect id="blue-effect"><profile_COMMON><technique sid="common"><lambert>
      <diffuse><color sid="diffuse">0.05 0.1 0.9 1</color></diffuse>
    </lambert></technique></profile_COMMON></effect>
  </library_effects>
  <library_materials><material id="blue" name="blue"><instance_effect url="#blue-effect"/></material></library_materials>
  <library_geometries>
    <geometry id="cube" name="cube"><mesh>
      <source id="cube-pos"><float_array id="cube-pos-array" count="{3 * len(V)}">{positions}</float_array>
        <technique_common><accessor source="#cube-pos-array" count="{len(V)}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="cube-vtx"><input semantic="POSITION" source="#cube-pos"/></vertices>
      <triangles material="blue" count="{len(F)}"><input semantic="VERTEX" source="#cube-vtx" offset="0"/><p>{indices}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="cube-node" name="cube">
      <instance_geometry url="#cube"><bind_material><technique_common>
        <instance_material symbol="blue" target="#blue"/>
      </technique_common></bind_material></instance_geometry>
    </node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")
