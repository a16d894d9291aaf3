#!/usr/bin/env python3
"""Prints each benchmark's rate (its control_steps, env_steps or updates counter, else
iterations per second) and its ratio to the first benchmark of the file (the in-run baseline). Reads Google Benchmark CSV output (median rows when repetitions are used)."""
import csv
import io
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}

path = sys.argv[1]
text = open(path).read()
start = text.index("name,")  # Google Benchmark writes a context preamble before the table
rows = [r for r in csv.DictReader(io.StringIO(text[start:]))]
medians = [r for r in rows if r["name"].endswith("_median")] or rows
base = None
print(f"{path}:")
print(f"{'benchmark':48s} {'time/iter':>12s} {'rate/s':>16s} {'substeps/s':>14s} {'ratio':>8s}")
for r in medians:
    name = r["name"].replace("_median", "")
    seconds = float(r["real_time"]) * UNIT[r["time_unit"]]
    # the benchmark's own rate counter, else iterations per second of wall clock
    rate = float(r.get("control_steps") or r.get("env_steps") or 0) or float(r.get("updates") or 0) or 1.0 / seconds
    sub = float(r.get("substeps") or 0)
    if base is None:
        base = rate
    print(f"{name:48s} {float(r['real_time']):10.1f}{r['time_unit']:>2s} {rate:16.1f} {sub:14.0f} {rate / base:8.3f}")
