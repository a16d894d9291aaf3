#!/usr/bin/env python3
"""Google Benchmark JSON -> CSV with the union of every benchmark's counters as columns.

    bench/json_to_csv.py RESULT.json RESULT.csv

Google Benchmark's own CSV reporter aborts when the benchmarks of one program have different
counters ("All counters must be present in each run"); bench/run.sh therefore writes JSON and
converts it here. A counter a benchmark does not have is an empty cell."""
import csv
import json
import sys

FIXED = ["name", "iterations", "real_time", "cpu_time", "time_unit"]
SKIP = set(FIXED) | {"family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
                     "repetition_index", "threads", "aggregate_name", "aggregate_unit", "label",
                     "error_occurred", "error_message"}

data = json.load(open(sys.argv[1]))
rows = data["benchmarks"]
counters = []
for r in rows:
    for k, v in r.items():
        if k not in SKIP and k not in counters and isinstance(v, (int, float)):
            counters.append(k)
with open(sys.argv[2], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(FIXED + counters)
    for r in rows:
        w.writerow([r.get(k, "") for k in FIXED] + [r.get(k, "") for k in counters])
