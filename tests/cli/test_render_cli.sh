#!/usr/bin/env bash
# CLI tests of the pictures: render (stills and --animate videos), run --snapshots and --videos,
# report and tools/plot_learning_curves.py, run as a user runs them with no display; PNG content
# is checked with tests/render/png_probe.py, videos with tests/render/video_probe.py.
# Usage: DOCKSIM=path/to/docksim test_render_cli.sh REPO_ROOT
set -u
source "$(dirname "$0")/lib.sh"
unset DISPLAY WAYLAND_DISPLAY
probe() { /usr/bin/python3 "$root/tests/render/png_probe.py" "$@"; }
# check_size NAME FILE W H
check_size() { [ "$(probe size "$2" 2>/dev/null)" = "$3 $4" ]; check "$1: $2 is $3x$4 (got $(probe size "$2" 2>&1))" $?; }
# Colours of the end markers (docksim/scene_builder: docked green, failed red).
green="64 235 89"
red="242 46 46"

scen="$root/scenarios/paper-2d.yaml"
veh="$root/assets/vehicles/deepleng.yaml"
demo="$root/assets/actions/demo-maneuver.csv"
small=(--size 480x270)

# --- run --snapshots: one picture per episode and the overview
"$bin" run "$scen" --episodes 3 --out "$tmp/run" --snapshots > "$tmp/run.log" 2>&1
check "run --snapshots runs" $?
grep -q "wrote 4 pictures in .*/snapshots/" "$tmp/run.log"
check "run --snapshots says where its pictures are" $?
for n in 000 001 002; do check_size "episode snapshot" "$tmp/run/snapshots/episode_$n.png" 960 540; done
check_size "overview" "$tmp/run/snapshots/overview.png" 1280 720
docked=$(grep -c '"success": true' "$tmp/run/summary.json")
"$bin" render --run "$tmp/run" --no-legend --no-vehicle --out "$tmp/overview_clean.png" > /dev/null  # no legend swatches
[ "$docked" -gt 0 ] && [ "$(probe count "$tmp/overview_clean.png" $green)" -gt 20 ]
check "docked episodes ($docked) end in green squares in the overview" $?

# --- render: the scenario alone from every camera but chase; size honoured; not blank
for cam in top side iso; do
  "$bin" render "$scen" --camera $cam "${small[@]}" --out "$tmp/$cam.png" > /dev/null
  check "render --camera $cam" $?
  check_size "render $cam" "$tmp/$cam.png" 480 270
  [ "$(probe colours "$tmp/$cam.png")" -gt 100 ]
  check "render $cam is not blank" $?
done
"$bin" render "$scen" --size 333x177 --samples 1 --out "$tmp/odd.png" > /dev/null
check_size "odd size" "$tmp/odd.png" 333 177
"$bin" render "$scen" --out "$tmp/default.png" > /dev/null
check_size "default size" "$tmp/default.png" 1280 720

# --- a run directory in one figure; the scenario comes from its summary.json
"$bin" render --run "$tmp/run" "${small[@]}" --no-legend --out "$tmp/sub/dir/run_top.png" > "$tmp/log.txt"
check "render --run without a scenario, into a new directory" $?
grep -q "3 trajectories, $docked docked" "$tmp/log.txt"
check "render reports trajectories and docked count" $?
[ "$(probe count "$tmp/sub/dir/run_top.png" $green)" -gt 5 ]
check "run figure shows green end markers" $?
"$bin" render "$scen" --run "$tmp/run" --camera chase --time 10 "${small[@]}" --out "$tmp/chase.png" > /dev/null
check "render chase at a time" $?

# --- a failed, pose-only trajectory (simulate output): red end marker, no green
"$bin" simulate "$veh" --actions "$demo" --mode planar --start -6,4,2,0,0,0 --out "$tmp/demo.csv" > /dev/null
"$bin" render "$scen" --trajectory "$tmp/demo.csv" "${small[@]}" --out "$tmp/demo.png" > /dev/null
check "render a simulate trajectory" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" "${small[@]}" --no-legend --out "$tmp/demo_clean.png" > /dev/null
[ "$(probe count "$tmp/demo_clean.png" $red)" -gt 5 ] && [ "$(probe count "$tmp/demo_clean.png" $green)" -eq 0 ]
check "not docked: red end marker, no green" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" --time 5 "${small[@]}" --out "$tmp/t5.png" > /dev/null
check "render --time" $?
cmp -s "$tmp/demo.png" "$tmp/t5.png"
[ $? -ne 0 ]
check "the vehicle moves with --time" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" "${small[@]}" --out "$tmp/demo2.png" > /dev/null
cmp -s "$tmp/demo.png" "$tmp/demo2.png"
check "two renders are identical" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" "${small[@]}" --no-fog --out "$tmp/nofog.png" > /dev/null
! cmp -s "$tmp/demo.png" "$tmp/nofog.png"
check "--no-fog changes the picture" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" --trajectory "$tmp/run/episodes/episode_000.csv" \
  "${small[@]}" --out "$tmp/two.png" > "$tmp/log.txt"
grep -q "2 trajectories" "$tmp/log.txt"
check "several --trajectory files" $?

# --- legends: on by default, --no-legend leaves them out
"$bin" render "$scen" --trajectory "$tmp/demo.csv" "${small[@]}" --no-legend --out "$tmp/nolegend.png" > /dev/null
check "render --no-legend" $?
! cmp -s "$tmp/demo.png" "$tmp/nolegend.png"
check "--no-legend changes the picture" $?

# --- videos: MP4 and GIF read back by tests/render/video_probe.py (not by the libraries that wrote them)
vprobe() { /usr/bin/python3 "$root/tests/render/video_probe.py" "$@"; }
rows=$(grep -c '^[0-9]' "$tmp/demo.csv")  # one frame a control step, the first row to the last, + 1 s held
"$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --size 320x180 --out "$tmp/vid/demo.mp4" > "$tmp/log.txt"
check "render --animate to MP4" $?
read -r w h frames codec <<< "$(vprobe mp4 "$tmp/vid/demo.mp4")"
[ "$w $h" = "320 180" ] && [ "$frames" -eq $((rows - 1 + 10)) ] && [ "$codec" = avc1 ]
check "MP4: 320x180, $((rows - 1 + 10)) frames, H.264 (got $w $h $frames $codec)" $?
grep -q "$((rows - 1 + 10)) frames: .* at 10 fps, 5x real time, h264 (libx264)" "$tmp/log.txt"
check "render --animate says frames, fps, speed and codec" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --size 320x180 --out "$tmp/vid/demo2.mp4" > /dev/null
cmp -s "$tmp/vid/demo.mp4" "$tmp/vid/demo2.mp4"
check "two MP4s of the same input are identical" $?
"$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --camera chase --size 240x136 --fps 20 --speed 20 \
  --out "$tmp/vid/demo.gif" > /dev/null
check "render --animate to GIF (chase camera)" $?
read -r w h frames colours <<< "$(vprobe gif "$tmp/vid/demo.gif")"
[ "$w $h" = "240 136" ] && [ "$frames" -eq $(( (rows - 1 + 1) / 2 + 20 )) ] && [ "$colours" -eq 256 ]
check "GIF: 240x136, one frame per second of episode + 1 s held at 20 fps (got $w $h $frames $colours)" $?
"$bin" run "$scen" --episodes 1 --out "$tmp/vrun" --videos > "$tmp/log.txt" 2>&1
check "run --videos" $?
grep -q "wrote 1 videos in .*/videos/" "$tmp/log.txt" && [ "$(vprobe mp4 "$tmp/vrun/videos/episode_000.mp4" | cut -d' ' -f1-2)" = "1280 720" ]
check "run --videos writes DIR/videos/episode_000.mp4 at 1280x720" $?

# --- bad input: one clear message, exit status 2, nothing written
printf 't,x,y,z,phi,theta,psi\n0,0,0,2,0,0,0\n0.5,1,abc,2,0,0,0\n' > "$tmp/bad.csv"
printf 't,x,y,z,phi,theta\n0,0,0,2,0,0\n' > "$tmp/nopsi.csv"
never="$tmp/never.png"
expect_error "unknown camera" "unknown camera 'fisheye' (expected top, side, iso or chase)" \
  "$bin" render "$scen" --camera fisheye --out "$never"
expect_error "size 0" "--size: 0x720 px is out of range (width and height must be 1..8192)" \
  "$bin" render "$scen" --size 0x720 --out "$never"
expect_error "absurd size" "--size: 9000x100 px is out of range" "$bin" render "$scen" --size 9000x100 --out "$never"
expect_error "malformed size" "--size: expected WxH in pixels, e.g. 1280x720 (got '640by480')" \
  "$bin" render "$scen" --size 640by480 --out "$never"
expect_error "bad samples" "--samples: 9 is out of range (expected 1..4)" "$bin" render "$scen" --samples 9 --out "$never"
expect_error "unreadable trajectory" "no_such.csv: cannot open file" \
  "$bin" render "$scen" --trajectory "$tmp/no_such.csv" --out "$never"
expect_error "malformed trajectory" "bad.csv:3:7: y: expected a finite number (got 'abc')" \
  "$bin" render "$scen" --trajectory "$tmp/bad.csv" --out "$never"
expect_error "missing pose column" "nopsi.csv: header: missing column 'psi' (a trajectory needs t,x,y,z,phi,theta,psi)" \
  "$bin" render "$scen" --trajectory "$tmp/nopsi.csv" --out "$never"
expect_error "time outside" "--time 999 is outside the trajectory" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --time 999 --out "$never"
expect_error "time without trajectory" "--time needs a trajectory" "$bin" render "$scen" --time 3 --out "$never"
expect_error "chase without trajectory" "--camera chase follows the vehicle" \
  "$bin" render "$scen" --camera chase --out "$never"
expect_error "no scenario" "give a SCENARIO file" "$bin" render --out "$never"
expect_error "not a run directory" "not a run directory" "$bin" render "$scen" --run "$tmp" --out "$never"
expect_error "missing scenario" "nope.yaml: cannot open file" "$bin" render "$tmp/nope.yaml" --out "$never"
expect_error "no --out" "--out is required" "$bin" render "$scen"
expect_error "video without --animate" "is a video: add --animate" "$bin" render "$scen" --trajectory "$tmp/demo.csv" --out "$tmp/never.mp4"
expect_error "--animate into a PNG" "--animate writes a video, FILE.mp4 or FILE.gif" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --out "$never"
expect_error "--fps without --animate" "--fps and --speed go with --animate" "$bin" render "$scen" --fps 5 --out "$never"
expect_error "--fps out of range" "--fps: 0 is out of range (expected 1..60)" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --fps 0 --out "$tmp/never.mp4"
expect_error "GIF --fps out of range" "--fps: 60 is out of range (expected 1..50)" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --fps 60 --out "$tmp/never.gif"
expect_error "--speed 0" "--speed: 0 is out of range (expected > 0)" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --speed 0 --out "$tmp/never.mp4"
expect_error "odd MP4 size" "--size: an MP4 needs an even width and height (got 333x177)" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --size 333x177 --out "$tmp/never.mp4"
expect_error "--time with --animate" "--time is for a still picture" \
  "$bin" render "$scen" --trajectory "$tmp/demo.csv" --animate --time 3 --out "$tmp/never.mp4"
expect_error "--animate without a trajectory" "--animate needs a trajectory" "$bin" render "$scen" --animate --out "$tmp/never.mp4"
expect_error "--episode without --run" "--episode picks an episode of --run DIR" "$bin" render "$scen" --episode 1 --out "$never"
expect_error "--episode not in the run" "has no episode 7 (episodes/episode_007.csv)" \
  "$bin" render --run "$tmp/run" --episode 7 --out "$never"
[ -z "$(ls "$tmp" | grep -E 'never\.(mp4|gif)')" ]
check "failed videos leave no output behind" $?
[ ! -e "$never" ] && [ -z "$(ls "$tmp" | grep -F never.png.tmp)" ]
check "failed renders leave no output behind" $?

# --- report: results table, figures with relative links that exist, no training log yet
"$bin" report "$tmp/run" --out "$tmp/rep" > "$tmp/log.txt" 2>&1
check "report runs" $?
md="$tmp/rep/report.md"
grep -q "^## Results" "$md" && grep -q "| success rate | $docked of 3 episodes docked" "$md" && grep -q "return (mean ± std)" "$md"
check "report has the results table" $?
grep -q "No training log in this run directory" "$md"
check "report says there is no training log" $?
links=$(grep -o '](figures/[^)]*)' "$md" | sed 's/^](//; s/)$//')
n_links=$(echo "$links" | wc -l)
missing=0
for l in $links; do [ -s "$tmp/rep/$l" ] || { missing=1; echo "missing $l"; }; done
[ "$missing" -eq 0 ] && [ "$n_links" -eq 8 ]
check "report links overview, close-up, 3 time series and 3 snapshots, all present ($n_links links)" $?
grep -q "](/" "$md"
[ $? -ne 0 ]
check "report links are relative" $?
check_size "report overview" "$tmp/rep/figures/overview.png" 1280 720

# --- learning curves from synthetic training logs: three seeds, then one log
/usr/bin/python3 - "$tmp/run" <<'EOF'
import math, os, random, sys
for seed in range(3):
    d = os.path.join(sys.argv[1], f"seed_{seed}")
    os.makedirs(d, exist_ok=True)
    rnd, step = random.Random(seed), 0
    with open(os.path.join(d, "train_log.csv"), "w") as f:
        f.write("# synthetic\nstep,episode,return,length,success\n")
        for ep in range(300):
            n = rnd.randint(40, 150); step += n
            p = 1 / (1 + math.exp(-(step - 15000) / 4000))
            f.write(f"{step},{ep},{-20000 * (1 - p) + 12000 * p + rnd.gauss(0, 2000):.2f},{n},{int(rnd.random() < p)}\n")
EOF
"$bin" report "$tmp/run" > "$tmp/log.txt" 2>&1
check "report with training logs" $?
md="$tmp/run/report.md"
grep -q "](figures/learning_curves.png)" "$md" && grep -q "| seed_2 | 300 |" "$md" && grep -q "| mean ± std |" "$md"
check "report shows learning curves and the seeds' final values" $?
check_size "learning curves" "$tmp/run/figures/learning_curves.png" 1540 560
[ "$(probe colours "$tmp/run/figures/learning_curves.png")" -gt 100 ]
check "learning curves are drawn" $?
plot="$root/tools/plot_learning_curves.py"
/usr/bin/python3 "$plot" --out "$tmp/one.png" "$tmp/run/seed_0/train_log.csv" > "$tmp/log.txt"
check "plot script with one log" $?
grep -q "| seed_0 | 300 |" "$tmp/log.txt"
check "plot script labels a log by its directory" $?
printf 'step,return\n1,2\n' > "$tmp/short_log.csv"
expect_error "plot script: missing column" "short_log.csv:1: missing column 'success'" \
  /usr/bin/python3 "$plot" --out "$tmp/never_lc.png" "$tmp/short_log.csv"
printf 'step,return,success\n1,2,1\n2,oops,0\n' > "$tmp/nan_log.csv"
expect_error "plot script: bad number" "nan_log.csv:3:2: return: expected a finite number (got 'oops')" \
  /usr/bin/python3 "$plot" --out "$tmp/never_lc.png" "$tmp/nan_log.csv"
[ ! -e "$tmp/never_lc.png" ]
check "plot script writes nothing on bad input" $?
DOCKSIM_PYTHON=/bin/false "$bin" report "$tmp/run" --out "$tmp/rep_fail" > /dev/null 2> "$tmp/err.txt"
[ $? -eq 1 ] && grep -q "learning curves failed" "$tmp/err.txt" && grep -q "could not be drawn" "$tmp/rep_fail/report.md"
check "report: a failing plot script is an error, and the report says so" $?

# --- report: bad input
mkdir -p "$tmp/empty_dir"
expect_error "report of a non-run directory" "not a run directory" "$bin" report "$tmp/empty_dir"
mkdir -p "$tmp/nosum/episodes" && cp "$tmp/run/episodes/episode_000.csv" "$tmp/nosum/episodes/"
expect_error "report: episodes but no scenario" "no scenario for the episodes" "$bin" report "$tmp/nosum"
"$bin" report "$tmp/nosum" --scenario "$scen" > /dev/null 2>&1 && grep -q "No \`summary.json\` in this directory" "$tmp/nosum/report.md" \
  && [ -s "$tmp/nosum/figures/episode_000.png" ]
check "report of episodes without a summary, given the scenario" $?
printf '{ not json' > "$tmp/nosum/summary.json"
expect_error "report: bad summary.json" "summary.json: not valid JSON" "$bin" report "$tmp/nosum" --scenario "$scen"

# --- report of a training directory: learning curves only, scenario from config.json
mkdir -p "$tmp/train" && cp "$tmp/run/seed_1/train_log.csv" "$tmp/train/"
printf '{"config": {}, "scenario": {"file": "%s"}}\n' "$scen" > "$tmp/train/config.json"
"$bin" report "$tmp/train" > /dev/null 2>&1
check "report of a training directory" $?
grep -q "# docksim report: paper-2d" "$tmp/train/report.md" && grep -q "No episode trajectories" "$tmp/train/report.md" \
  && grep -q "](figures/learning_curves.png)" "$tmp/train/report.md" && [ -s "$tmp/train/figures/learning_curves.png" ]
check "training report: scenario named, curves drawn, no trajectories" $?

finish "cli render"
