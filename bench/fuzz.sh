#!/usr/bin/env bash
# Long libFuzzer runs of every reader harness (tests/fuzz), from their seeds (tests/fuzz/run_fuzz.sh):
#   bench/fuzz.sh [RUNS] [JOBS] [TARGET ...]     (default 1000000 executions per target, 2 at a time)
#   FUZZ_SECONDS=600 bench/fuzz.sh ...           (also stop each target after this many seconds)
#   kill -USR1 <pid of a fuzz_TARGET>            (stop one gracefully: its row is written, with its count)
#   FUZZ_CONTINUE=1 bench/fuzz.sh RUNS 1 TARGET  (continue TARGET's corpus of an earlier run instead of
#                                                 starting from the seeds; the row says from how many inputs)
# Needs the fuzz preset built: cmake --preset fuzz && cmake --build --preset fuzz -j2
# Writes bench/results/<machine>/fuzz.csv (one row per target: executions, seconds, executions per
# second, peak memory, corpus growth, result) and the libFuzzer logs to build-fuzz/fuzz-long/. A
# crash, leak, sanitizer report or input slower than 1 s stops that target; its input is in
# build-fuzz/fuzz-long/<target>/artifacts/ (make it a regression input under tests/fuzz/regression/).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-1000000}
jobs=${2:-2}
shift 2 2>/dev/null || shift $#
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scenario vehicle mesh actions npz sweep)
build=$root/build-fuzz
work=$build/fuzz-long
source "$root/bench/machine_name.sh"
out="$root/bench/results/$machine"
mkdir -p "$out" "$work"
load=$(cut -d" " -f1-3 /proc/loadavg)

csv=$out/fuzz.csv
[ -f "$csv" ] || echo "target,executions,seconds,executions_per_second,peak_rss_mb,seed_inputs,corpus_inputs,result,compiler,date,load_average_at_start,jobs" > "$csv"

# One target: its libFuzzer run, then its row of the CSV (appended as it ends, so an interrupted
# batch keeps the targets it finished; an earlier row of the same target stays: the file is a history).
run_one() {
  local t=$1 start end status execs rss seeds corpus secs rate result
  start=$(date +%s.%N)
  # Inputs are written to a RAM file system when there is one: a stall of the machine while a full
  # build and the tests ran beside the runs (disk writeback, probably) once made two harnesses
  # exceed the 1 s limit in the same second on inputs that take 30-100 ms.
  local continued=""
  if [ "${FUZZ_CONTINUE:-0}" = 1 ] && [ -d "$work/$t/corpus" ]; then
    continued="; continued an earlier run's corpus of $(ls "$work/$t/corpus" | wc -l) inputs"
  fi
  local tmpdir=${FUZZ_TMPDIR:-/tmp}
  [ -z "${FUZZ_TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ] && tmpdir=/dev/shm
  TMPDIR=$tmpdir LSAN_OPTIONS=suppressions=$root/tests/lsan.supp ASAN_OPTIONS=detect_leaks=1 \
    FUZZ_CONTINUE=${FUZZ_CONTINUE:-0} "$root/tests/fuzz/run_fuzz.sh" "$build/tests/fuzz/fuzz_$t" "$t" "$work/$t" \
    -runs="$runs" ${FUZZ_SECONDS:+-max_total_time=$FUZZ_SECONDS} > "$work/$t.log" 2>&1
  status=$?
  end=$(date +%s.%N)
  execs=$(grep -m1 'stat::number_of_executed_units' "$work/$t.log" | awk '{print $2}')
  rss=$(grep -m1 'stat::peak_rss_mb' "$work/$t.log" | awk '{print $2}')
  seeds=$(wc -l < "$work/$t/seeds.txt")
  corpus=$(ls "$work/$t/corpus" | wc -l)
  secs=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }')
  rate=$(awk -v n="${execs:-0}" -v s="$secs" 'BEGIN { printf "%.1f", n / s }')
  # A run stopped early on request (kill -USR1: libFuzzer exits gracefully with its stats, status 0)
  # or by --max_total_time is clean but short of RUNS: the row says so.
  if [ "$status" -eq 0 ] && [ "${execs:-0}" -ge "$runs" ]; then result=clean
  elif [ "$status" -eq 0 ]; then result="clean; stopped before $runs executions"
  else result="FAILED: $(ls "$work/$t/artifacts" | head -1)"; fi
  result="$result$continued"
  echo "$t,${execs:-0},$secs,$rate,${rss:-},$seeds,$corpus,$result,$(clang++-14 --version | head -1 | sed 's/,//g'),$(date -u +%Y-%m-%d),$load,$jobs" >> "$csv"
  printf '%-9s %10s executions in %8.1f s (%s/s), %s\n' "$t" "${execs:-0}" "$secs" "$rate" "$result"
  [ "$status" -eq 0 ]
}

failed=0
i=0
pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  i=$((i + 1))
  if [ $((i % jobs)) -eq 0 ]; then
    for p in "${pids[@]}"; do wait "$p" || failed=1; done
    pids=()
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
echo "results in $csv"
exit $failed
