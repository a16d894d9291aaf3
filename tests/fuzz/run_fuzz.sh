#!/usr/bin/env bash
# Runs one libFuzzer harness from a copy of its committed seed corpus:
#   run_fuzz.sh FUZZER SEED_DIR WORK_DIR [libFuzzer options...]
# WORK_DIR/corpus gets the seeds and what the run adds; a crash, leak, timeout or slow input is
# written to WORK_DIR/artifacts/ and the exit status is non-zero.
set -euo pipefail
fuzzer=$1 seeds=$2 work=$3
shift 3
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus/"
exec "$fuzzer" "$work/corpus" -artifact_prefix="$work/artifacts/" -timeout=1 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 "$@"
