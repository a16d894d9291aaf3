#!/usr/bin/python3
"""Re-checks docksim eval's success flags from a second side: for every episode record of every
eval*.json under the given directories, is the final nose position inside the scenario's capture
volume (read from the scenario file the JSON names; for a scenario without one, scored with the
paper's box, inside that box)? A success flag whose nose is not inside, or
an episode that ends inside but unflagged (possible: the heading or pitch tolerance, or the time
limit in the pose), is counted. Heading and pitch are not in the records, so this checks the
position only.

  /usr/bin/python3 tools/check_final_noses.py results/agents/ppo [more dirs]
Exit status 1 if any flagged success has its nose outside the capture volume.
"""
import glob
import json
import math
import os
import sys

import yaml


def paper_box_test(s):
    """The paper's open-water box (scenarios/README.md "paper_box"): the nose in the docking region
    with x - goal_x in x_range, |y - goal_y| <= y_tolerance (and |z - goal_z| <= z_tolerance in 6
    DOF). Positions only, like the capture test."""
    six = s.get("mode", "planar") != "planar"
    dock = s["station"].get("docking", {})
    succ = dock.get("success", {})
    region = dock.get("region", {})
    length = region.get("length", 3.5)
    ty, tz = math.tan(region.get("half_angle_y", 0.4)), math.tan(region.get("half_angle_z", 0.3))
    x0, x1 = succ.get("x_range", [-1.0, 0.0])
    ytol, ztol = succ.get("y_tolerance", 1.0), succ.get("z_tolerance", 0.5)

    def inside(n):  # n: nose relative to the goal, station frame
        d = -n[0]
        ok = 0.0 <= d <= length and abs(n[1]) <= d * ty and x0 <= n[0] <= x1 and abs(n[1]) <= ytol
        return ok and (not six or (abs(n[2]) <= d * tz and abs(n[2]) <= ztol))
    return inside


def capture_test(scenario_path):
    s = yaml.safe_load(open(scenario_path))
    six = s.get("mode", "planar") != "planar"
    if "capture_volume" not in s["station"].get("docking", {}):
        return paper_box_test(s)  # a wall-less scenario scored with the paper's box
    cv = s["station"]["docking"]["capture_volume"]
    goal = s["station"]["docking"].get("goal", [0.0, 0.0, 0.0])
    if cv["shape"] == "cylinder":
        x0, x1 = cv["x_range"]
        ay, az = cv.get("axis", [0.0, 0.0])
        r = cv["radius"]

        def inside(n):  # n: nose relative to the goal, station frame
            x, y, z = (n[i] + goal[i] for i in range(3))
            rho = math.hypot(y - ay, z - az) if six else abs(y - ay)
            return x0 <= x <= x1 and rho <= r
    else:
        lo, hi = cv["min"], cv["max"]

        def inside(n):
            p = [n[i] + goal[i] for i in range(3)]
            return all(lo[i] <= p[i] <= hi[i] for i in range(3 if six else 2))
    return inside


def main(dirs):
    bad_total = 0
    for d in dirs:
        for path in sorted(glob.glob(os.path.join(d, "**", "eval*.json"), recursive=True)):
            j = json.load(open(path))
            if "runs" not in j or "scenario" not in j:
                continue
            inside = capture_test(j["scenario"])
            flagged = bad = unflagged_inside = n = 0
            for run in j["runs"]:
                for r in run["records"]:
                    n += 1
                    ok = inside(r["final_nose_m"])
                    flagged += bool(r["success"])
                    bad += bool(r["success"]) and not ok
                    unflagged_inside += (not r["success"]) and ok
            bad_total += bad
            print(f"{os.path.relpath(path)}: {flagged}/{n} flagged docked, {bad} of them with the nose outside the "
                  f"capture volume, {unflagged_inside} unflagged with the nose inside")
    return 1 if bad_total else 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
