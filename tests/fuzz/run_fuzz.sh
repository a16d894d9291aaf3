#!/usr/bin/env bash
# Runs one libFuzzer harness from a copy of its seeds:
#   run_fuzz.sh FUZZER TARGET WORK_DIR [libFuzzer options...]
# The seeds are the shipped files of that kind, read where they live (scenarios/, sweeps/,
# assets/), plus what only the harness needs in corpus/<TARGET>/ (mesh files with their format
# byte, tiny policies and a checkpoint, a two-column actions file). WORK_DIR/corpus gets the seeds
# and what the run adds (WORK_DIR/seeds.txt lists the seeds); a crash, leak, timeout or slow input
# is written to WORK_DIR/artifacts/ and the exit status is non-zero.
# FUZZ_CONTINUE=1 keeps the corpus WORK_DIR/corpus of an earlier run (a long run continued in a
# later sitting: libFuzzer's whole state is its corpus) and adds the seeds to it; otherwise the
# work directory starts afresh.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
fuzzer=$1 target=$2 work=$3
shift 3
case $target in
  scenario) seeds=("$root"/scenarios/*.yaml) ;;
  vehicle)  seeds=("$root"/assets/vehicles/*.yaml "$here"/corpus/vehicle/*) ;;
  mesh)     seeds=("$here"/corpus/mesh/*) ;;
  actions)  seeds=("$root"/assets/actions/*.csv "$here"/corpus/actions/*) ;;
  npz)      seeds=("$here"/corpus/npz/*) ;;
  sweep)    seeds=("$root"/sweeps/*.yaml) ;;
  *) echo "run_fuzz.sh: unknown target '$target' (expected scenario, vehicle, mesh, actions, npz or sweep)" >&2; exit 2 ;;
esac
if [ "${FUZZ_CONTINUE:-0}" = 1 ] && [ -d "$work/corpus" ]; then
  rm -rf "$work/artifacts"
else
  rm -rf "$work"
fi
mkdir -p "$work/corpus" "$work/artifacts"
cp "${seeds[@]}" "$work/corpus/"
printf '%s\n' "${seeds[@]}" > "$work/seeds.txt"
exec "$fuzzer" "$work/corpus" -artifact_prefix="$work/artifacts/" -timeout=1 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 "$@"
