#!/usr/bin/env bash
# CLI tests: run the docksim binary as a user does and check outputs and error messages.
# Usage: DOCKSIM=path/to/docksim test_cli.sh REPO_ROOT
set -u
source "$(dirname "$0")/lib.sh"

veh="$root/assets/vehicles/deepleng.yaml"
demo="$root/assets/actions/demo-maneuver.csv"

# --- simulate: the shipped demo, planar and 6dof, outputs as documented
"$bin" simulate "$veh" --actions "$demo" --out "$tmp/traj.csv" --mode planar > "$tmp/log.txt"
check "simulate planar runs" $?
head -1 "$tmp/traj.csv" | grep -qx 't,x,y,z,phi,theta,psi,u,v,w,p,q,r,rpm_surge,rpm_lat_rear,rpm_lat_front,rpm_vert_rear,rpm_vert_front'
check "trajectory header" $?
rows=$(($(wc -l < "$tmp/traj.csv") - 1)); actions=$(grep -vc -e '^surge' -e '^#' "$demo")
[ "$rows" -eq $((actions + 1)) ]
check "one row per control step plus the initial state ($rows rows, $actions actions)" $?
grep -q "trajectory written to" "$tmp/log.txt"
check "simulate prints where its output is" $?
"$bin" simulate "$veh" --actions "$demo" --out "$tmp/traj2.csv" --mode planar > /dev/null
cmp -s "$tmp/traj.csv" "$tmp/traj2.csv"
check "same inputs give a byte-identical trajectory" $?
"$bin" simulate "$veh" --actions "$demo" --out "$tmp/traj6.csv" --mode 6dof --current 0.2,0.1,0 --physics-step 0.005 > /dev/null
check "simulate 6dof with current and finer step" $?
awk -F, 'NR==2 {exit !($4 == 2)}' "$tmp/traj.csv"
check "default start depth is 2 m" $?
# A scenario's map obstacles collide in simulate as in run: full surge from 3 m in front of
# sonar-2d's pile (radius 0.3 m at y = -8) stops with the nose on it (centre y = -8 + 0.3 + 1.35),
# not 15 m beyond it.
{ echo surge; for i in $(seq 30); do echo 1; done; } > "$tmp/surge.csv"
"$bin" simulate "$root/scenarios/sonar-2d.yaml" --actions "$tmp/surge.csv" --start -2.5,-5,2,0,0,-1.5707963 \
  --out "$tmp/pile.csv" > /dev/null &&
  awk -F, 'END {exit !($3 > -6.40 && $3 < -6.30)}' "$tmp/pile.csv"
check "simulate: the vehicle stops at the scenario's map obstacle" $?
"$bin" simulate --help | grep -q -- "--control-step"
check "simulate --help lists its options" $?

# --- bad input: one clear message, exit status 2, nothing written
printf 'surge,lat_rer\n0.5,0\n' > "$tmp/bad_name.csv"
expect_error "unknown thruster column" "unknown thruster column 'lat_rer' (did you mean 'lat_rear'?)" \
  "$bin" simulate "$veh" --actions "$tmp/bad_name.csv" --out "$tmp/never.csv"
printf 'surge\n0.5\n1.5\n' > "$tmp/range.csv"
expect_error "command out of range" "range.csv:3: surge: command out of range (got 1.5, expected a value in [-1, 1])" \
  "$bin" simulate "$veh" --actions "$tmp/range.csv" --out "$tmp/never.csv"
printf 'surge\n0.5\nabc\n' > "$tmp/nan.csv"
expect_error "non-numeric command" "nan.csv:3:1: surge: expected a finite number (got 'abc')" \
  "$bin" simulate "$veh" --actions "$tmp/nan.csv" --out "$tmp/never.csv"
printf 'surge,surge\n1,0\n' > "$tmp/dup_col.csv"
expect_error "duplicated thruster column" "dup_col.csv:1: header: thruster column 'surge' given twice (columns 1 and 2" \
  "$bin" simulate "$veh" --actions "$tmp/dup_col.csv" --out "$tmp/never.csv"
sed 's/name: lat_rear,/name: "lat,rear",/' "$veh" > "$tmp/comma_vehicle.yaml"
expect_error "a thruster name with a comma" "comma_vehicle.yaml:34:12: thrusters[1].name: a thruster name may hold letters, digits and '_' only (got 'lat,rear')" \
  "$bin" simulate "$tmp/comma_vehicle.yaml" --actions "$demo" --out "$tmp/never.csv"
expect_error "an hour-long control step at 0.1 ms" "--physics-step: too many physics steps per control step (got 3600 s / 0.0001 s = 3.6e+07, expected at most 100000)" \
  "$bin" simulate "$veh" --actions "$demo" --control-step 3600 --physics-step 0.0001 --out "$tmp/never.csv"
expect_error "a start inside the station" "--start: the pose (-0.5, 0, 2) m, (0, 0, 0) rad puts the vehicle's hull into the station's walls" \
  "$bin" simulate "$root/scenarios/paper-2d.yaml" --actions "$demo" --start -0.5,0,2,0,0,0 --out "$tmp/never.csv"
expect_error "a start inside a map obstacle" "--start: the pose (-2.5, -8, 2) m, (0, 0, 0) rad puts the vehicle's hull into map obstacle 0 (map.obstacles[0])" \
  "$bin" simulate "$root/scenarios/sonar-2d.yaml" --actions "$demo" --start -2.5,-8,2,0,0,0 --out "$tmp/never.csv"
expect_error "a start in the seabed" "--start: the pose (-6, 4, 7) m, (0, 0, 0) rad puts the vehicle's hull into the seabed" \
  "$bin" simulate "$root/scenarios/sonar-2d.yaml" --actions "$demo" --start -6,4,7,0,0,0 --out "$tmp/never.csv"
expect_error "a start with the hull out of the water" "--start: the pose (0, 0, 0.1) m, (0, 0, 0) rad puts part of the vehicle's hull out of the water (its top at depth -0.04 m" \
  "$bin" simulate "$veh" --actions "$demo" --start 0,0,0.1,0,0,0 --out "$tmp/never.csv"
printf 'surge,lat_rear\n0.5\n' > "$tmp/cols.csv"
expect_error "wrong column count" "cols.csv:2:1: wrong number of columns (got 1, expected 2 as in the header)" \
  "$bin" simulate "$veh" --actions "$tmp/cols.csv" --out "$tmp/never.csv"
# numeric options, every command: no negative seed wrapping to 2^64 - 1, no NaN or infinity
expect_error "negative --seed" "--seed: must not be negative (got -1)" \
  "$bin" run "$root/scenarios/paper-2d.yaml" --seed -1 --episodes 1 --out "$tmp/never_run"
expect_error "NaN --start" "--start: must be a finite number (got nan)" \
  "$bin" simulate "$veh" --actions "$tmp/range.csv" --start 0,nan,2,0,0,0 --out "$tmp/never.csv"
expect_error "infinite --current" "--current: must be a finite number (got inf)" \
  "$bin" simulate "$veh" --actions "$tmp/range.csv" --current inf,0,0 --out "$tmp/never.csv"
expect_error "negative train --seed" "train.seed: out of range (got -3" \
  "$bin" train "$root/scenarios/paper-2d.yaml" --seed -3 --out "$tmp/never_train"
[ ! -e "$tmp/never_run" ] && [ ! -e "$tmp/never.csv" ] && [ ! -e "$tmp/never_train" ]
check "bad numeric options write nothing" $?
expect_error "missing actions file" "no_such.csv: cannot open file" \
  "$bin" simulate "$veh" --actions "$tmp/no_such.csv" --out "$tmp/never.csv"
expect_error "missing vehicle file" "nope.yaml: cannot open file" \
  "$bin" simulate "$tmp/nope.yaml" --actions "$demo" --out "$tmp/never.csv"
sed 's/^mass: 74.0/mass: -74/' "$veh" > "$tmp/badveh.yaml"
mass_line=$(grep -n '^mass:' "$veh" | cut -d: -f1)
expect_error "bad vehicle value" "badveh.yaml:$mass_line:7: mass: out of range (got -74, expected a value in (0, inf])" \
  "$bin" simulate "$tmp/badveh.yaml" --actions "$demo" --out "$tmp/never.csv"
expect_error "physics step does not divide control step" "--physics-step: physics_step must divide the control step (got physics_step 0.03 s, control_step 0.5 s)" \
  "$bin" simulate "$veh" --actions "$demo" --out "$tmp/never.csv" --physics-step 0.03
expect_error "bad mode" "--mode" \
  "$bin" simulate "$veh" --actions "$demo" --out "$tmp/never.csv" --mode 4dof
[ ! -e "$tmp/never.csv" ] && [ -z "$(ls "$tmp" | grep -F never.csv.tmp)" ]
check "failed runs leave no output behind" $?

# --- validate and run on the shipped scenarios
"$bin" validate "$root/scenarios/paper-2d.yaml" > "$tmp/val.txt"
check "validate the paper scenario" $?
grep -q "station mesh .*2688 triangles" "$tmp/val.txt" && grep -q "actions       surge, lat_rear, lat_front" "$tmp/val.txt"
check "validate summarises the station and the actions" $?
grep -q "success       capture: nose in the cylinder x \[-1.8, 0\] m, radius 0.16 m" "$tmp/val.txt"
check "validate names the success test (the bore)" $?
for s in paper-2d-anderlini pyramid-3d currents-gauss-markov custom-mesh cross-current-2d cross-current-gm-2d cross-current-3d; do
  "$bin" validate "$root/scenarios/$s.yaml" > /dev/null
  check "validate $s" $?
done
"$bin" run "$root/scenarios/paper-2d.yaml" --episodes 3 --seed 4 --out "$tmp/run" > "$tmp/run.txt" 2> "$tmp/run_err.txt"
check "run the baseline" $?
[ -f "$tmp/run/summary.json" ] && [ -f "$tmp/run/events.csv" ] && [ "$(ls "$tmp/run/episodes" | wc -l)" -eq 3 ]
check "run writes summary, events and one trajectory per episode" $?
grep -q '"success_rate"' "$tmp/run/summary.json" && grep -q "^docked" "$tmp/run.txt" && grep -q "ETA" "$tmp/run_err.txt"
check "run prints the table and progress with an ETA" $?
head -1 "$tmp/run/events.csv" | grep -qx 'episode,t,event,x,y,z,nx,ny,nz,impulse,speed,zone'
check "events header" $?
head -1 "$tmp/run/episodes/episode_000.csv" | grep -q ',cmd_surge,cmd_lat_rear,cmd_lat_front,nose_x,nose_y,nose_z,reward,r_distance,r_thrust,r_align_y,r_align_yaw,r_goal,r_violation$'
check "run trajectory columns" $?
"$bin" run "$root/scenarios/paper-2d.yaml" --episodes 3 --seed 4 --out "$tmp/run2" > /dev/null 2>&1
cmp -s "$tmp/run/episodes/episode_002.csv" "$tmp/run2/episodes/episode_002.csv" && cmp -s "$tmp/run/summary.json" "$tmp/run2/summary.json"
check "same seed gives byte-identical runs" $?
"$bin" simulate "$root/scenarios/paper-2d.yaml" --actions "$demo" --out "$tmp/scen_traj.csv" > /dev/null
check "simulate accepts a scenario" $?
expect_error "validate a missing file" "nope.yaml: cannot open file" "$bin" validate "$tmp/nope.yaml"
expect_error "run with an unknown controller" "unknown controller" "$bin" run "$root/scenarios/paper-2d.yaml" --controller pid3000 --out "$tmp/never"
expect_error "run with zero episodes" "--episodes must be >= 1" "$bin" run "$root/scenarios/paper-2d.yaml" --episodes 0 --out "$tmp/never"
sed -e 's/  max_steps: 150 .*/  max_steps: -3/' -e "s|\.\./assets|$root/assets|" "$root/scenarios/paper-2d.yaml" > "$tmp/bad_scenario.yaml"
expect_error "bad scenario value" "bad_scenario.yaml:11:14: time.max_steps: out of range (got -3, expected >= 1)" \
  "$bin" validate "$tmp/bad_scenario.yaml"
# A capture volume through the tube's wall, one beside the station, a misspelt shape, and a
# colliding station without one: one message each with file, line and key, exit 2.
sed -e "s|\.\./assets|$root/assets|" -e 's/radius: 0.16, x_range/radius: 0.18, x_range/' "$root/scenarios/paper-2d.yaml" > "$tmp/wall.yaml"
expect_error "capture volume through the walls" "wall.yaml:29:21: station.docking.capture_volume: cuts through the station's walls" \
  "$bin" validate "$tmp/wall.yaml"
sed -e "s|\.\./assets|$root/assets|" -e 's/x_range: \[-1.8, 0.0\]}/x_range: [-1.8, 0.0], axis: [0.5, 0.0]}/' "$root/scenarios/paper-2d.yaml" > "$tmp/beside.yaml"
expect_error "capture volume beside the station" "beside.yaml:29:21: station.docking.capture_volume: reaches outside the station mesh" \
  "$bin" run "$tmp/beside.yaml" --out "$tmp/never"
sed -e "s|\.\./assets|$root/assets|" -e 's/shape: cylinder/shape: tube/' "$root/scenarios/paper-2d.yaml" > "$tmp/shape.yaml"
expect_error "capture volume shape" "shape.yaml:29:29: station.docking.capture_volume.shape: unknown capture volume shape (got 'tube'" \
  "$bin" validate "$tmp/shape.yaml"
sed -e "s|\.\./assets|$root/assets|" -e '/capture_volume:/d' -e 's/success: {type: capture, /success: {/' "$root/scenarios/paper-2d.yaml" > "$tmp/none.yaml"
expect_error "colliding station without a capture volume" "station.docking: a station with collisions needs a capture volume" \
  "$bin" validate "$tmp/none.yaml"
[ ! -e "$tmp/never" ]
check "bad capture volumes write nothing" $?

# --- stopped by SIGTERM: exit 128 + 15, no temporaries left, an earlier run untouched. (SIGINT is
# handled the same way; a script's `timeout -s INT` cannot show it: a non-interactive shell may
# start commands with SIGINT ignored, and an ignored signal is kept ignored.)
# The signal is sent once the run has written into its staging directory (not after a fixed time:
# on a loaded machine a run may not have started writing by then).
# term_when_writing PATTERN CMD...: runs CMD, sends SIGTERM once a path matching PATTERN exists
# (at most 60 s), returns CMD's exit status.
term_when_writing() {
  local pattern=$1; shift
  "$@" & local pid=$!
  for _ in $(seq 600); do
    compgen -G "$pattern" > /dev/null && break
    sleep 0.1
  done
  sleep 0.2
  kill -TERM $pid 2> /dev/null
  wait $pid
}
mkdir -p "$tmp/stop"
term_when_writing "$tmp/stop/*/episodes/*" "$bin" run "$root/scenarios/paper-2d.yaml" --episodes 5000 --out "$tmp/stop/run" \
  > /dev/null 2> "$tmp/stop_err.txt"
rc=$?
[ $rc -eq 143 ] && grep -q "stopped by SIGTERM: removed 1 temporaries" "$tmp/stop_err.txt" && [ -z "$(ls -A "$tmp/stop")" ]
check "run stopped by SIGTERM: exit 143, its staging directory removed, nothing else written" $?
"$bin" run "$root/scenarios/paper-2d.yaml" --episodes 1 --out "$tmp/stop/kept" > /dev/null 2>&1
cp "$tmp/stop/kept/summary.json" "$tmp/stop/summary_before.json"
term_when_writing "$tmp/stop/kept*.tmp*/episodes/*" "$bin" run "$root/scenarios/paper-2d.yaml" --episodes 5000 \
  --out "$tmp/stop/kept" --force > /dev/null 2>&1
rc=$?
[ $rc -eq 143 ] && cmp -s "$tmp/stop/kept/summary.json" "$tmp/stop/summary_before.json" \
  && [ -z "$(find "$tmp/stop" -name '*.tmp.*')" ] && [ "$(ls "$tmp/stop/kept/episodes" | wc -l)" -eq 1 ]
check "run --force stopped by SIGTERM: exit 143, the earlier run directory untouched, no temporaries" $?

finish "cli"
