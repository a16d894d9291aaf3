#!/usr/bin/python3
"""Reads a PNG with the standard library only (8-bit RGB/RGBA, non-interlaced: what docksim and
matplotlib write) and answers questions about it, for the CLI tests:

    png_probe.py size FILE                 -> "W H"
    png_probe.py pixel FILE COL ROW        -> "R G B"
    png_probe.py count FILE R G B [TOL]    -> number of pixels within TOL (default 12) per channel
    png_probe.py colours FILE              -> number of distinct RGB colours
"""
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG file")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise SystemExit(f"{path}: unsupported PNG (depth {depth}, colour type {colour})")
            bpp = 4 if colour == 6 else 3
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for r in range(height):
        ftype = raw[r * (stride + 1)]
        line = bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def main(argv):
    cmd, path = argv[1], argv[2]
    w, h, bpp, rows = read_png(path)
    if cmd == "size":
        print(w, h)
    elif cmd == "pixel":
        c, r = int(argv[3]), int(argv[4])
        print(*rows[r][c * bpp:c * bpp + 3])
    elif cmd == "count":
        want = [int(x) for x in argv[3:6]]
        tol = int(argv[6]) if len(argv) > 6 else 12
        n = 0
        for row in rows:
            for i in range(0, w * bpp, bpp):
                if all(abs(row[i + k] - want[k]) <= tol for k in range(3)):
                    n += 1
        print(n)
    elif cmd == "colours":
        print(len({row[i:i + 3] for row in rows for i in range(0, w * bpp, bpp)}))
    else:
        raise SystemExit(f"unknown command {cmd}")


if __name__ == "__main__":
    main(sys.argv)
