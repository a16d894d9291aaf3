#!/usr/bin/env python3
"""Which engine folder needs which (issue 17): prints every folder's dependencies on other
folders — through the docksim/*.h headers its .cpp, .h and public headers include — and the
ones that point up the layer order below, i.e. against the ground floor.

    /usr/bin/python3 tools/folder_deps.py            (from the repository root)

A public header (engine/include/docksim/X.h) belongs to the folder holding X.cpp, else to the
folder whose .cpp includes it first, else to the folder named in HEADER_ONLY.
"""
import collections
import glob
import os
import re
import sys

# Lowest first: a folder may use the folders before it. The order the engine is meant to have.
LAYERS = ["math", "util", "io", "currents", "thrusters", "vehicle", "hydrodynamics", "mesh",
          "station", "model", "physics", "sim", "sensing", "scenario", "task", "render", "video", "scene"]
HEADER_ONLY = {"types.h": "math", "temp_files.h": "io", "yaml_node.h": "io", "mesh.h": "mesh",
               "render.h": "render", "render_shapes.h": "render", "sensor_def.h": "sensing",
               "scenario.h": "scenario", "video.h": "video", "model.h": "model", "state.h": "model",
               "input_limits.h": "io", "task.h": "scenario", "env_api.h": "task"}
# task.h holds TaskDef, the task section of a scenario file: the scenario reader fills it and
# ScenarioDef holds it (DockingEnv, in task/, reads it), so it is the scenario's definition.
INCLUDE = re.compile(r'#include "docksim/([\w]+\.h)"')


def main():
    src, inc = "engine/src", "engine/include/docksim"
    folders = sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)))
    owner = {}
    for h in os.listdir(inc):
        stem = h[:-2]
        for f in folders:
            if os.path.exists(os.path.join(src, f, stem + ".cpp")):
                owner[h] = f
    for h in os.listdir(inc):
        if h in owner:
            continue
        for f in folders:
            for c in glob.glob(os.path.join(src, f, "*.cpp")):
                with open(c) as fh:
                    if fh.readline().strip() == '#include "docksim/%s"' % h:
                        owner[h] = f
        owner.setdefault(h, HEADER_ONLY.get(h, "?"))
    files = collections.defaultdict(list)
    for f in folders:
        files[f] += [p for p in glob.glob(os.path.join(src, f, "*")) if p.endswith((".cpp", ".h"))]
    for h, f in owner.items():
        files[f].append(os.path.join(inc, h))
    deps = collections.defaultdict(set)
    for f, paths in files.items():
        for p in paths:
            with open(p) as fh:
                for h in INCLUDE.findall(fh.read()):
                    g = owner.get(h, "?")
                    if g != f:
                        deps[f].add(g)
    rank = {f: i for i, f in enumerate(LAYERS)}
    up = []
    for f in sorted(deps):
        for g in sorted(deps[f]):
            if rank.get(g, 99) > rank.get(f, 99):
                up.append((f, g))
    width = max(len(f) for f in deps) if deps else 4
    for f in LAYERS + sorted(set(deps) - set(LAYERS)):
        print("%-*s -> %s" % (width, f, ", ".join(sorted(deps.get(f, ()))) or "-"))
    print("\n%d upward dependencies (against the order %s):" % (len(up), " < ".join(LAYERS)))
    for f, g in up:
        print("  %s -> %s" % (f, g))
    unknown = sorted(h for h, f in owner.items() if f == "?")
    if unknown:
        print("headers without a folder: " + ", ".join(unknown))
    return 0


if __name__ == "__main__":
    sys.exit(main())
