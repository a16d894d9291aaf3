#!/usr/bin/env python3
"""Prints each benchmark's rate and its ratio to the first benchmark of the file (the
in-run baseline). Reads Google Benchmark CSV output (median rows when repetitions are used)."""
import csv
import io
import sys

path = sys.argv[1]
text = open(path).read()
start = text.index("name,")  # Google Benchmark writes a context preamble before the table
rows = [r for r in csv.DictReader(io.StringIO(text[start:]))]
medians = [r for r in rows if r["name"].endswith("_median")] or rows
base = None
print(f"{path}:")
print(f"{'benchmark':48s} {'time/iter':>12s} {'steps/s':>16s} {'substeps/s':>14s} {'ratio':>8s}")
for r in medians:
    name = r["name"].replace("_median", "")
    rate = float(r.get("control_steps") or r.get("env_steps") or 0) or 1e9 / float(r["real_time"])
    sub = float(r.get("substeps") or 0)
    if base is None:
        base = rate
    print(f"{name:48s} {float(r['real_time']):10.1f}{r['time_unit']:>2s} {rate:16.1f} {sub:14.0f} {rate / base:8.3f}")
