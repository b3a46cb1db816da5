#!/usr/bin/env python3
# Usage: make_sketchup_fixtures.py tests/data
"""Writes SketchUp-style Z_UP Collada boxes with a scaled node matrix (test fixtures that look like OMPL.app's)."""
import sys

def raw(p):
    """SketchUp's exports that OMPL.app ships put the height along -y of the file, under a Z_UP tag; Assimp's
    Z_UP conversion, (x, y, z) -> (x, z, -y), turns it into z. Planned coordinates -> file coordinates."""
    x, y, z = p
    return (x, -z, y)

def box(lo, hi):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [raw((x, y, z)) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    f = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4), (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2),
         (1, 3, 7), (1, 7, 5)]
    return v, f

def dae(boxes, matrix, name):
    geoms, nodes = [], []
    for i, (lo, hi) in enumerate(boxes):
        v, f = box(lo, hi)
        pos = " ".join(f"{c:g}" for p in v for c in p)
        tri = " ".join(str(k) for t in f for k in t)
        vertex_input = f'<input semantic="VERTEX" source="#{name}{i}-vtx" offset="0"/>'
        geoms.append(f"""    <geometry id="{name}{i}" name="{name}{i}">
      <mesh>
        <source id="{name}{i}-pos">
          <float_array id="{name}{i}-pos-array" count="{3 * len(v)}">{pos}</float_array>
          <technique_common><accessor source="#{name}{i}-pos-array" count="{len(v)}" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="{name}{i}-vtx"><input semantic="POSITION" source="#{name}{i}-pos"/></vertices>
        <triangles count="{len(f)}">{vertex_input}<p>{tri}</p></triangles>
      </mesh>
    </geometry>""")
        nodes.append(f'        <node id="n{i}" name="n{i}"><instance_geometry url="#{name}{i}"/></node>')
    m = " ".join(f"{c:g}" for c in matrix)
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <contributor><authoring_tool>ompl_ext test fixture, SketchUp-style</authoring_tool></contributor>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
{chr(10).join(geoms)}
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="model" name="model">
        <matrix>{m}</matrix>
{chr(10).join(nodes)}
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"""

out = sys.argv[1]
# Robot: a 4 x 2 box, 0..2 high, off-centre at (6, 8); the node scales by 0.5: a 2 x 1 x 1 body centred at (3, 4).
open(f"{out}/sketchup_robot.dae", "w").write(
    dae([((4, 7, 0), (8, 9, 2))], [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1], "robot"))
# (the node matrices act on file coordinates: a shift (tx, ty, tz) there is (tx, tz, -ty) after import)
# World: two walls authored at a scale of 10 and shifted by (-5, 0): x in [-5, 5] (0.1 ... 0.2 thick walls).
open(f"{out}/sketchup_world.dae", "w").write(
    dae([((-0.1, -1, 0), (0.1, 0.4, 1)), ((0.4, -0.4, 0), (0.6, 1, 1))],
        [10, 0, 0, -5, 0, 10, 0, 0, 0, 0, 10, 0, 0, 0, 0, 1], "world"))
