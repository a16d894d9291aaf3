#!/usr/bin/env bash
# Data-parallel PPO, 1 rank against 2 (mpirun -n 2): `docksim train scenarios/paper-2d.yaml --algo
# ppo` with the paper's networks and docksim's PPO defaults (rollouts of 2048 steps in total,
# 10 epochs of minibatches of 64 in total), one thread per rank, no evaluation or checkpoint
# until the end, STEPS steps (default 20480: 10 rollouts). Each configuration runs REPS times
# (default 3), alternating, so background load hits both alike.
#   bench/mpi_ppo.sh [BUILD_DIR] [STEPS] [REPS]
# Writes bench/results/<machine>/mpi_ppo.csv: ranks,rep,steps,wall_s,cpu_s,steps_per_s,
# cpu_s_per_kstep,load1 — wall-clock throughput, and CPU seconds (user + system of all ranks)
# per 1000 steps, which shows the cost of the communication and of the smaller per-rank
# minibatches even on a loaded machine (where 2 ranks also win a larger share of the cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
steps=${2:-20480}
reps=${3:-3}
docksim=$build/tools/docksim
source "$root/bench/machine_name.sh"
out="$root/bench/results/$machine"
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpirun=(mpirun)
[ "$(id -u)" -eq 0 ] && mpirun+=(--allow-run-as-root)
args=(train "$root/scenarios/paper-2d.yaml" --algo ppo --steps "$steps" --set train.threads=1
      --set train.eval_every=0 --set train.checkpoint_every=0 --set train.eval_episodes=1)
csv="ranks,rep,steps,wall_s,cpu_s,steps_per_s,cpu_s_per_kstep,load1"
for rep in $(seq "$reps"); do
  for ranks in 1 2; do
    load=$(cut -d" " -f1 /proc/loadavg)
    cmd=("$docksim" "${args[@]}" --out "$tmp/r${ranks}_$rep")
    [ "$ranks" -gt 1 ] && cmd=("${mpirun[@]}" -n "$ranks" "${cmd[@]}")
    /usr/bin/time -f "%e %U %S" -o "$tmp/time" "${cmd[@]}" > /dev/null 2>&1
    read -r wall user sys < "$tmp/time"
    line=$(awk -v r="$ranks" -v k="$rep" -v n="$steps" -v w="$wall" -v u="$user" -v s="$sys" -v l="$load" \
      'BEGIN { printf "%d,%d,%d,%.2f,%.2f,%.0f,%.3f,%s", r, k, n, w, u + s, n / w, 1000 * (u + s) / n, l }')
    csv+=$'\n'"$line"
    echo "$line"
  done
done
echo "$csv" > "$out/mpi_ppo.csv"
echo "# measured $(date -u +%Y-%m-%dT%H:%M), $(nproc) cores, load average at the end $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/mpi_ppo.csv"
/usr/bin/python3 - "$out/mpi_ppo.csv" <<'EOF'
import csv, statistics, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#"))]
med = {k: (statistics.median(float(r["steps_per_s"]) for r in rows if r["ranks"] == k),
           statistics.median(float(r["cpu_s_per_kstep"]) for r in rows if r["ranks"] == k)) for k in ("1", "2")}
print(f"median steps/s: 1 rank {med['1'][0]:.0f}, 2 ranks {med['2'][0]:.0f} (x{med['2'][0] / med['1'][0]:.2f}); "
      f"CPU s per 1000 steps: {med['1'][1]:.2f} vs {med['2'][1]:.2f}")
EOF
echo "results in $out/mpi_ppo.csv"
