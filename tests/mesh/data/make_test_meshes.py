#!/usr/bin/python3
"""Write the small meshes of tests/mesh/data (run: /usr/bin/python3 tests/mesh/data/make_test_meshes.py).

Every file holds the same box, once placed in the world, so a test can check each format (and
each format's own transforms) against one hand-computed answer:

    x in [1, 2],  y in [-0.5, 3],  z in [0.25, 0.75]      area 11.5 m^2, 8 corners, 12 triangles

  box.obj             quads, coordinates as above
  box_two_objects.obj the same box as two OBJ objects (two assimp meshes) sharing corners
  box_ascii.stl       ASCII STL
  box_binary.stl      binary STL
  box.ply             ASCII PLY, quads
  box_zup.dae         Collada declaring Z_UP; centred geometry under a node <translate>
  box_cm.dae          Collada declaring Y_UP and <unit meter="0.01">, coordinates in cm
  box_yup.gltf        glTF 2 (embedded buffer), authored Y-up: file coordinates (x, -z, y), under a
                      parent node scaled 2x and a child node translated; loads as the box with y_up
  box_yup.glb         the same glTF as a binary GLB

All numbers are dyadic (exact in float32). Output is deterministic.
"""
import base64
import json
import os
import struct

LO = (1.0, -0.5, 0.25)
HI = (2.0, 3.0, 0.75)
HERE = os.path.dirname(os.path.abspath(__file__))


def corners(lo, hi):
    return [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def quads(verts):
    """Six faces as corner-index quads, wound counter-clockwise seen from outside."""
    centre = tuple(sum(v[n] for v in verts) / 8.0 for n in range(3))
    faces = []
    for axis in range(3):
        for side in (0, 1):
            q = [i for i in range(8) if ((i >> axis) & 1) == side]
            q = [q[0], q[1], q[3], q[2]]  # bit order -> cycle around the face
            nrm = cross(sub(verts[q[1]], verts[q[0]]), sub(verts[q[2]], verts[q[0]]))
            out = sub(verts[q[0]], centre)
            if sum(a * b for a, b in zip(nrm, out)) < 0:
                q.reverse()
            faces.append(q)
    return faces


def triangles(faces):
    return [t for q in faces for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def g(v):
    return "%.9g" % v


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, name), mode) as f:
        f.write(data)


def obj(verts, faces, split=False):
    lines = ["# docksim test box (tests/mesh/data/make_test_meshes.py)"]
    lines += ["v %s %s %s" % tuple(g(c) for c in v) for v in verts]
    for n, q in enumerate(faces):
        if n == 0 or (split and n == 3):
            lines.append("o part%d" % (0 if n == 0 else 1))
        lines.append("f " + " ".join(str(i + 1) for i in q))
    return "\n".join(lines) + "\n"


def facet_normal(verts, t):
    n = cross(sub(verts[t[1]], verts[t[0]]), sub(verts[t[2]], verts[t[0]]))
    length = sum(x * x for x in n) ** 0.5
    return tuple(x / length + 0.0 for x in n)


def ascii_stl(verts, tris):
    lines = ["solid box"]
    for t in tris:
        lines.append("  facet normal %s %s %s" % tuple(g(c) for c in facet_normal(verts, t)))
        lines.append("    outer loop")
        lines += ["      vertex %s %s %s" % tuple(g(c) for c in verts[i]) for i in t]
        lines += ["    endloop", "  endfacet"]
    return "\n".join(lines + ["endsolid box"]) + "\n"


def binary_stl(verts, tris):
    out = [b"docksim test box, binary STL".ljust(80, b" "), struct.pack("<I", len(tris))]
    for t in tris:
        out.append(struct.pack("<12fH", *facet_normal(verts, t), *(c for i in t for c in verts[i]), 0))
    return b"".join(out)


def ply(verts, faces):
    head = ["ply", "format ascii 1.0", "comment docksim test box", "element vertex 8",
            "property float x", "property float y", "property float z", "element face 6",
            "property list uchar int vertex_indices", "end_header"]
    body = ["%s %s %s" % tuple(g(c) for c in v) for v in verts]
    body += ["4 " + " ".join(str(i) for i in q) for q in faces]
    return "\n".join(head + body) + "\n"


def collada(verts, faces, up, meter, translate):
    floats = " ".join(g(c) for v in verts for c in v)
    p = " ".join(str(i) for q in faces for i in q)
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="unit" meter="{g(meter)}"/>
    <up_axis>{up}</up_axis>
  </asset>
  <library_geometries>
    <geometry id="box-mesh" name="box">
      <mesh>
        <source id="box-positions">
          <float_array id="box-positions-array" count="24">{floats}</float_array>
          <technique_common>
            <accessor source="#box-positions-array" count="8" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vertices">
          <input semantic="POSITION" source="#box-positions"/>
        </vertices>
        <polylist count="6">
          <input semantic="VERTEX" source="#box-vertices" offset="0"/>
          <vcount>4 4 4 4 4 4</vcount>
          <p>{p}</p>
        </polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="box" name="box" type="NODE">
        <translate sid="location">{" ".join(g(c) for c in translate)}</translate>
        <instance_geometry url="#box-mesh" name="box"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#Scene"/>
  </scene>
</COLLADA>
"""


def gltf_parts():
    """JSON dict (without buffer uri) and binary buffer of the Y-up glTF box."""
    # World box (x, y, z) authored Y-up is (x, -z, y) in the file; the parent node scales by 2 and
    # the child translates, so the mesh itself is the file box halved, centred at the origin.
    file_lo = (LO[0], -HI[2], LO[1])
    file_hi = (HI[0], -LO[2], HI[1])
    centre = tuple((a + b) / 4.0 for a, b in zip(file_lo, file_hi))
    half = tuple((b - a) / 4.0 for a, b in zip(file_lo, file_hi))
    verts = corners(tuple(-h for h in half), half)
    tris = triangles(quads(verts))
    positions = b"".join(struct.pack("<3f", *v) for v in verts)
    indices = b"".join(struct.pack("<3H", *t) for t in tris)
    doc = {
        "asset": {"version": "2.0", "generator": "docksim tests/mesh/data/make_test_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "parent", "scale": [2.0, 2.0, 2.0], "children": [1]},
                  {"name": "box", "translation": list(centre), "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(positions) + len(indices)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices), "target": 34963}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
             "min": [-h for h in half], "max": list(half)},
            {"bufferView": 1, "componentType": 5123, "count": len(tris) * 3, "type": "SCALAR"}],
    }
    return doc, positions + indices


def glb(doc, binary):
    js = json.dumps(doc, sort_keys=True).encode("ascii")
    js += b" " * (-len(js) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def main():
    verts = corners(LO, HI)
    faces = quads(verts)
    tris = triangles(faces)
    write("box.obj", obj(verts, faces))
    write("box_two_objects.obj", obj(verts, faces, split=True))
    write("box_ascii.stl", ascii_stl(verts, tris))
    write("box_binary.stl", binary_stl(verts, tris))
    write("box.ply", ply(verts, faces))

    centre = tuple((a + b) / 2.0 for a, b in zip(LO, HI))
    centred = [sub(v, centre) for v in verts]
    write("box_zup.dae", collada(centred, faces, "Z_UP", 1.0, centre))
    write("box_cm.dae", collada([tuple(100.0 * c for c in v) for v in centred], faces, "Y_UP", 0.01,
                                tuple(100.0 * c for c in centre)))

    doc, binary = gltf_parts()
    write("box_yup.glb", glb(doc, binary))
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(binary).decode("ascii")
    write("box_yup.gltf", json.dumps(doc, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
