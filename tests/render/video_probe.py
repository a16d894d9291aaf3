#!/usr/bin/python3
"""Reads a video file docksim wrote with the standard library only, independently of the
libraries that wrote it (giflib, FFmpeg), for the CLI tests:

    video_probe.py gif FILE   -> "W H FRAMES COLOURS"  (logical screen, image descriptors, global
                                 palette size); checks the block structure to the trailer
    video_probe.py mp4 FILE   -> "W H FRAMES CODEC"    (the video track's tkhd size, its stsz
                                 sample count and its stsd sample entry: avc1 or mp4v)
"""
import struct
import sys


def gif(path):
    d = open(path, "rb").read()
    if d[:6] not in (b"GIF87a", b"GIF89a"):
        raise SystemExit(f"{path}: not a GIF")
    w, h, flags = struct.unpack("<HHB", d[6:11])
    pos, colours = 13, 0
    if flags & 0x80:
        colours = 2 << (flags & 7)
        pos += 3 * colours
    frames = 0

    def skip_sub_blocks(p):
        while d[p] != 0:
            p += 1 + d[p]
        return p + 1

    while True:
        b = d[pos]
        if b == 0x3B:  # trailer
            break
        if b == 0x21:  # extension
            pos = skip_sub_blocks(pos + 2)
        elif b == 0x2C:  # image descriptor
            x, y, iw, ih, f = struct.unpack("<HHHHB", d[pos + 1:pos + 10])
            if x + iw > w or y + ih > h:
                raise SystemExit(f"{path}: frame {frames} leaves the screen")
            pos += 10
            if f & 0x80:
                pos += 3 * (2 << (f & 7))
            pos = skip_sub_blocks(pos + 1)  # LZW minimum code size, then the data
            frames += 1
        else:
            raise SystemExit(f"{path}: unexpected block 0x{b:02x} at {pos}")
    return f"{w} {h} {frames} {colours}"


def boxes(d, start, end):
    pos = start
    while pos + 8 <= end:
        size, kind = struct.unpack(">I4s", d[pos:pos + 8])
        hdr = 8
        if size == 1:
            size, hdr = struct.unpack(">Q", d[pos + 8:pos + 16])[0], 16
        elif size == 0:
            size = end - pos
        yield kind.decode("latin-1"), pos + hdr, pos + size
        pos += size


def find(d, start, end, path):
    for kind, b, e in boxes(d, start, end):
        if kind == path[0]:
            return (b, e) if len(path) == 1 else find(d, b, e, path[1:])
    return None


def mp4(path):
    d = open(path, "rb").read()
    moov = find(d, 0, len(d), ["moov"])
    if not moov:
        raise SystemExit(f"{path}: no moov box")
    for kind, b, e in boxes(d, *moov):
        if kind != "trak":
            continue
        hdlr = find(d, b, e, ["mdia", "hdlr"])
        if not hdlr or d[hdlr[0] + 8:hdlr[0] + 12] != b"vide":
            continue
        tkhd = find(d, b, e, ["tkhd"])
        w, h = struct.unpack(">II", d[tkhd[1] - 8:tkhd[1]])
        stsz = find(d, b, e, ["mdia", "minf", "stbl", "stsz"])
        (count,) = struct.unpack(">I", d[stsz[0] + 8:stsz[0] + 12])
        stsd = find(d, b, e, ["mdia", "minf", "stbl", "stsd"])
        codec = d[stsd[0] + 12:stsd[0] + 16].decode("latin-1")
        return f"{w >> 16} {h >> 16} {count} {codec}"
    raise SystemExit(f"{path}: no video track")


if __name__ == "__main__":
    kind, path = sys.argv[1], sys.argv[2]
    print(gif(path) if kind == "gif" else mp4(path))
