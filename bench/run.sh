#!/usr/bin/env bash
# Runs docksim's benchmarks from a release build and commits-ready CSV results:
#   bench/run.sh [BUILD_DIR]     (default build/)
# Writes bench/results/<machine>/<program>.csv and machine.txt, and prints the ratios of each
# benchmark against the baseline of its program (bench/ratios.py).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
source "$root/bench/machine_name.sh"
out="$root/bench/results/$machine"
mkdir -p "$out"
{
  echo "machine: $machine"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')"
  echo "cores: $(nproc)"
  echo "memory: $(free -g | awk '/Mem:/ {print $2}') GiB"
  echo "compiler: $(c++ --version | head -1)"
  echo "flags: -O3 -march=native (release preset)"
  echo "date: $(date -u +%Y-%m-%d)"
  echo "load average at start: $(cut -d" " -f1-3 /proc/loadavg)"
} > "$out/machine.txt"
for prog in "$build"/bench/docksim_bench_*; do
  name=$(basename "$prog")
  json=$(mktemp)
  "$prog" --benchmark_out="$json" --benchmark_out_format=json \
          --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > /dev/null
  /usr/bin/python3 "$root/bench/json_to_csv.py" "$json" "$out/${name#docksim_bench_}.csv"  # see json_to_csv.py
  rm -f "$json"
  /usr/bin/python3 "$root/bench/ratios.py" "$out/${name#docksim_bench_}.csv"
done
echo "results in $out"
