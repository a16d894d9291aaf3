#!/usr/bin/env bash
# CLI tests of sensing: `docksim map` (outputs, every bad-input path) and the sonar columns of
# `docksim run` trajectories. Usage: DOCKSIM=path/to/docksim test_map_cli.sh REPO_ROOT
set -u
source "$(dirname "$0")/lib.sh"
voxels() { awk '/occupied voxels/ {print $3}' "$1"; }

s2="$root/scenarios/sonar-2d.yaml"
paper="$root/scenarios/paper-2d.yaml"

# --- docksim map: a .bt file OctoMap tools open, and the numbers it prints
"$bin" map "$s2" --out "$tmp/s2.bt" > "$tmp/map.txt" 2> "$tmp/map_err.txt"
check "map sonar-2d runs" $?
[ -s "$tmp/s2.bt" ] && head -1 "$tmp/s2.bt" | grep -qx "# Octomap OcTree binary file"
check "map writes an OctoMap binary tree" $?
for field in "resolution       0.05 m" "mapped region    x [-11.000, 11.000], y [-11.000, 11.000], z [0.000, 6.050] m" \
             "occupied voxels" "occupied bounds" "memory" "seabed flat at 6 m" "wrote $tmp/s2.bt"; do
  grep -qF -- "$field" "$tmp/map.txt"
  check "map prints '$field'" $?
done
[ ! -s "$tmp/map_err.txt" ]
check "map prints nothing on stderr (OctoMap's chatter is kept out)" $?
"$bin" map "$paper" --out "$tmp/p05.bt" > "$tmp/p05.txt" && "$bin" map "$paper" --out "$tmp/p10.bt" --resolution 0.1 > "$tmp/p10.txt"
check "map paper-2d at two resolutions" $?
grep -qF "resolution       0.1 m (--resolution)" "$tmp/p10.txt"
check "--resolution overrides the scenario's" $?
v05=$(voxels "$tmp/p05.txt"); v10=$(voxels "$tmp/p10.txt")
[ "$v05" -gt $((3 * v10)) ] && [ "$v05" -lt $((6 * v10)) ]
check "the station's surface voxels scale as 1/r^2 ($v05 at 5 cm, $v10 at 10 cm)" $?
"$bin" map "$s2" --out "$tmp/s2b.bt" > /dev/null 2>&1 && cmp -s "$tmp/s2.bt" "$tmp/s2b.bt"
check "the same scenario gives a byte-identical map" $?
"$bin" map --help | grep -q -- "--resolution"
check "map --help lists its options" $?
# --- the file's axes: ENU (z up, for octovis) by default, the world's NED with --frame ned
grep -qF "file axes        ENU: x east, y north, z up" "$tmp/map.txt"
check "map writes ENU by default and says so" $?
"$bin" map --help | grep -q -- "--frame TEXT=enu"
check "map --help lists --frame with its default enu" $?
"$bin" map "$s2" --out "$tmp/s2_ned.bt" --frame ned > "$tmp/ned.txt" 2>&1 && grep -qF "file axes        NED" "$tmp/ned.txt"
check "map --frame ned" $?
cmp -s "$tmp/s2.bt" "$tmp/s2_ned.bt"
[ $? -ne 0 ] && [ "$(voxels "$tmp/ned.txt")" = "$(voxels "$tmp/map.txt")" ]
check "ENU and NED files differ and hold the same voxels" $?
expect_error "bad --frame" "--frame must be enu or ned (got 'up')" "$bin" map "$s2" --out "$tmp/never.bt" --frame up

# --- bad input: exit status 2 with one clear message, nothing written
# edit KEY_SED OUT: a copy of sonar-2d with one line changed and its paths made absolute
edit() { sed -e "$1" -e "s|\.\./assets/|$root/assets/|" "$s2" > "$2"; }
expect_error "resolution 0" "--resolution must be a finite number > 0 [m] (got 0)" \
  "$bin" map "$s2" --out "$tmp/never.bt" --resolution 0
expect_error "negative resolution" "--resolution must be a finite number > 0 [m] (got -0.1)" \
  "$bin" map "$s2" --out "$tmp/never.bt" --resolution -0.1
expect_error "resolution too fine" "use a coarser resolution or smaller bounds" \
  "$bin" map "$s2" --out "$tmp/never.bt" --resolution 0.0005
expect_error "not a .bt name" "--out: expected a .bt file name" \
  "$bin" map "$s2" --out "$tmp/never.txt"
expect_error "missing output directory" "--out: directory '$tmp/no_such_dir' does not exist" \
  "$bin" map "$s2" --out "$tmp/no_such_dir/never.bt"
expect_error "missing scenario" "nope.yaml: cannot open file" \
  "$bin" map "$tmp/nope.yaml" --out "$tmp/never.bt"
expect_error "missing --out" "--out is required" \
  "$bin" map "$s2"
edit 's/^  resolution: 0.05 .*/  resolution: 0/' "$tmp/bad_res.yaml"
line=$(grep -n '^  resolution: 0$' "$tmp/bad_res.yaml" | cut -d: -f1)
expect_error "scenario resolution 0" "bad_res.yaml:$line:15: map.resolution: out of range (got 0, expected a value in (0, inf])" \
  "$bin" map "$tmp/bad_res.yaml" --out "$tmp/never.bt"
edit 's/^    beams: 32$/    beams: 0/' "$tmp/bad_beams.yaml"
line=$(grep -n '^    beams: 0$' "$tmp/bad_beams.yaml" | cut -d: -f1)
expect_error "sensor beams 0" "bad_beams.yaml:$line:12: sensors[0].beams: out of range (got 0, expected an integer in [1, 4096], the limit)" \
  "$bin" validate "$tmp/bad_beams.yaml"
edit 's/^    fov_deg: 120$/    fov_deg: 400/' "$tmp/bad_fov.yaml"
expect_error "sensor fov 400 deg" "sensors[0].fov_deg: field of view out of range (got 6.98132 rad = 400 deg, expected (0, 2 pi] rad = (0, 360] deg)" \
  "$bin" run "$tmp/bad_fov.yaml" --episodes 1 --out "$tmp/never_run"
edit 's/^    type: multibeam_fan .*/    type: multibeam-fan/' "$tmp/bad_type.yaml"
expect_error "unknown sensor type" "unknown sensor type (got 'multibeam-fan', did you mean 'multibeam_fan'?" \
  "$bin" map "$tmp/bad_type.yaml" --out "$tmp/never.bt"
[ -z "$(ls "$tmp" | grep -e never)" ]
check "failed commands leave no output behind" $?

# --- docksim run and validate with sonar
"$bin" validate "$s2" | grep -qF "observation   41 values"
check "validate counts the sonar observation (9 + 32)" $?
"$bin" run "$s2" --episodes 1 --seed 4 --out "$tmp/run" > /dev/null 2>&1
check "run sonar-2d" $?
csv="$tmp/run/episodes/episode_000.csv"
head -1 "$csv" | tr ',' '\n' | grep -c '^range_fan_[0-9][0-9]$' | grep -qx 32
check "trajectory has one range_fan_NN column per beam" $?
head -1 "$csv" | grep -q ',range_fan_00,range_fan_01,' && head -1 "$csv" | grep -q ',range_fan_31$'
check "range columns are last, in beam order" $?
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /^range_fan_/) c[i] = 1; next }
         { for (i in c) { if ($i < 0 || $i > 15) bad = 1; if ($i < 15) hit = 1 } }
         END { exit bad || !hit }' "$csv"
check "ranges lie in [0, max_range] and some beams return" $?
"$bin" run "$s2" --episodes 1 --seed 4 --out "$tmp/run2" > /dev/null 2>&1 && cmp -s "$csv" "$tmp/run2/episodes/episode_000.csv"
check "the same seed gives the same noisy ranges" $?
"$bin" run "$paper" --episodes 1 --out "$tmp/run_paper" > /dev/null 2>&1
! head -1 "$tmp/run_paper/episodes/episode_000.csv" | grep -q range_
check "no range columns without sensors" $?

finish "map cli"
