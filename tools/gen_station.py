#!/usr/bin/python3
"""Generate docksim's default docking station: a funnel (entrance cone + tube + back plate).

    /usr/bin/python3 tools/gen_station.py            # (re)write assets/stations/funnel_station.{obj,stl}
    /usr/bin/python3 tools/gen_station.py --check    # exit 1 unless the committed files match
    /usr/bin/python3 tools/gen_station.py --out DIR  # write somewhere else

Geometry (metres, station frame S; see assets/stations/README.md):
  * the axis of the funnel is the x axis; the opening faces -x, so a vehicle docks travelling +x;
  * y and z complete a right-handed frame (z down when the station sits unrotated in NED);
  * the origin is the goal position of the vehicle's nose tip: the inner face of the back plate
    is the plane x = 0, so a vehicle pushed fully home has its nose tip exactly at the origin.

The wall is a closed solid shell: the (x, r) profile below is one closed polygon (inner surface,
back plate, outer surface, mouth rim) revolved about the x axis with SEGMENTS facets. Every
vertex is rounded to float32 before it is written, and the OBJ prints the shortest decimal that
reads back as that float32, so the OBJ and the binary STL hold bit-identical vertices and
re-running the script reproduces both files byte for byte. Pure Python (math, struct) only.
"""
import argparse
import hashlib
import math
import os
import struct
import sys

# ---- dimensions [m] -----------------------------------------------------------------------------
TUBE_INNER_RADIUS = 0.17    # 0.34 m bore for a 0.28 m hull: 30 mm radial clearance
WALL = 0.02                 # radial wall thickness of cone and tube; thickness of the back plate
TUBE_LENGTH = 1.80          # throat to the inner face of the back plate (x = 0)
CONE_LENGTH = 0.80          # mouth to throat
MOUTH_INNER_RADIUS = 0.55   # 1.10 m mouth
SEGMENTS = 64               # facets around the axis (multiple of 4: extremes lie on the y, z axes)
MAX_STEP = 0.30             # longest profile edge; longer edges are split (collision cost grows with
                            # the triangles near the hull, so no finer than the geometry needs)

X_THROAT = -TUBE_LENGTH
X_MOUTH = X_THROAT - CONE_LENGTH


def profile():
    """Closed wall profile in (x, r), counter-clockwise, r = 0 only on the back plate centre."""
    ri, ro, rm = TUBE_INNER_RADIUS, TUBE_INNER_RADIUS + WALL, MOUTH_INNER_RADIUS
    return [
        (X_MOUTH, rm),          # inner mouth edge
        (X_THROAT, ri),         # inner throat (cone meets tube)
        (0.0, ri),              # inner tube meets the back plate
        (0.0, 0.0),             # back plate inner face, on the axis
        (WALL, 0.0),            # back plate outer face, on the axis
        (WALL, ro),             # outer back corner
        (X_THROAT, ro),         # outer throat
        (X_MOUTH, rm + WALL),   # outer mouth edge; the rim back to the first point is a flat annulus
    ]


def f32(v):
    """Round to the nearest float32 (and turn -0.0 into +0.0)."""
    return struct.unpack("<f", struct.pack("<f", v))[0] + 0.0


def fmt32(v):
    """Shortest decimal that reads back as the float32 v."""
    if v == 0.0:
        return "0"
    for digits in range(1, 10):
        s = "%.*g" % (digits, v)
        if f32(float(s)) == v:
            return s
    raise AssertionError(v)


def unit_circle(n):
    """cos, sin of 2*pi*k/n, exactly symmetric: one quadrant computed, three rotated by 90 deg."""
    assert n % 4 == 0
    q = n // 4
    first = [(math.cos(2.0 * math.pi * j / n), math.sin(2.0 * math.pi * j / n)) for j in range(q)]
    first[0] = (1.0, 0.0)
    out = []
    for quadrant in range(4):
        for c, s in first:
            for _ in range(quadrant):
                c, s = -s, c
            out.append((c + 0.0, s + 0.0))
    return out


def build():
    """Returns (vertices, triangles): float32-exact (x, y, z) tuples and 0-based index triples."""
    # Sample the profile: split every edge into steps of at most MAX_STEP.
    poly = profile()
    samples = []
    for i, (xa, ra) in enumerate(poly):
        xb, rb = poly[(i + 1) % len(poly)]
        steps = max(1, math.ceil(math.hypot(xb - xa, rb - ra) / MAX_STEP - 1e-9))
        samples += [(xa + (xb - xa) * k / steps, ra + (rb - ra) * k / steps) for k in range(steps)]

    # One ring of SEGMENTS vertices per sample; a sample on the axis is a single vertex.
    circle = unit_circle(SEGMENTS)
    vertices, rings = [], []
    for x, r in samples:
        if r == 0.0:
            rings.append([len(vertices)] * SEGMENTS)
            vertices.append((f32(x), 0.0, 0.0))
        else:
            rings.append(list(range(len(vertices), len(vertices) + SEGMENTS)))
            vertices += [(f32(x), f32(r * c), f32(r * s)) for c, s in circle]

    # Each profile step sweeps a band of quads; split each quad into two triangles wound so the
    # normals point out of the wall (the profile is counter-clockwise), dropping the one that
    # collapses where a ring is the axis point.
    triangles = []
    for i in range(len(rings)):
        a, b = rings[i], rings[(i + 1) % len(rings)]
        for k in range(SEGMENTS):
            k1 = (k + 1) % SEGMENTS
            for tri in ((a[k], b[k], a[k1]), (a[k1], b[k], b[k1])):
                if len(set(tri)) == 3:
                    triangles.append(tri)
    return vertices, triangles


def signed_volume(vertices, triangles):
    vol = 0.0
    for i, j, k in triangles:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = vertices[i], vertices[j], vertices[k]
        vol += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
    return vol / 6.0


def to_obj(vertices, triangles):
    lo = [min(v[i] for v in vertices) for i in range(3)]
    hi = [max(v[i] for v in vertices) for i in range(3)]
    lines = [
        "# docksim funnel docking station, generated by tools/gen_station.py -- do not edit by hand",
        "# units: metres; frame: x = funnel axis, opening faces -x; origin = nose goal (inner face of back plate)",
        "# bounds: min (%s %s %s) max (%s %s %s)" % tuple(fmt32(v) for v in lo + hi),
        "# vertices: %d, triangles: %d" % (len(vertices), len(triangles)),
        "o funnel_station",
    ]
    lines += ["v %s %s %s" % tuple(fmt32(c) for c in v) for v in vertices]
    lines += ["f %d %d %d" % (i + 1, j + 1, k + 1) for i, j, k in triangles]
    return ("\n".join(lines) + "\n").encode("ascii")


def to_binary_stl(vertices, triangles):
    header = b"docksim funnel_station (tools/gen_station.py), units m, opening faces -x"
    out = [header.ljust(80, b" "), struct.pack("<I", len(triangles))]
    for tri in triangles:
        a, b, c = (vertices[i] for i in tri)
        u = [b[n] - a[n] for n in range(3)]
        w = [c[n] - a[n] for n in range(3)]
        nrm = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        length = math.sqrt(sum(x * x for x in nrm))
        out.append(struct.pack("<12fH", *[x / length for x in nrm], *a, *b, *c, 0))
    return b"".join(out)


def main():
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.join(repo, "assets", "stations"), help="output folder")
    parser.add_argument("--check", action="store_true", help="compare with the files in --out instead of writing")
    args = parser.parse_args()

    vertices, triangles = build()
    volume = signed_volume(vertices, triangles)
    assert volume > 0.0, "triangles must be wound with outward normals"
    files = {
        "funnel_station.obj": to_obj(vertices, triangles),
        "funnel_station.stl": to_binary_stl(vertices, triangles),
    }
    print("vertices %d, triangles %d, wall volume %.6f m^3" % (len(vertices), len(triangles), volume))
    status = 0
    for name, data in files.items():
        path = os.path.join(args.out, name)
        digest = hashlib.sha256(data).hexdigest()
        if args.check:
            try:
                with open(path, "rb") as f:
                    same = f.read() == data
            except OSError:
                same = False
            print("%s %s  %s" % ("ok     " if same else "DIFFERS", digest, path))
            status |= 0 if same else 1
        else:
            os.makedirs(args.out, exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
            print("wrote   %s  %s (%d bytes)" % (digest, path, len(data)))
    return status


if __name__ == "__main__":
    sys.exit(main())
