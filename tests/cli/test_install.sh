#!/usr/bin/env bash
# `cmake --install`: install into a temporary prefix, move the prefix elsewhere, run the installed
# docksim from another working directory on its default scenario (data found relative to the
# executable, not the source tree), and import the installed Python package when it was built.
# Usage: DOCKSIM=path/to/docksim test_install.sh REPO_ROOT BUILD_DIR PYTHON_BUILT(ON/OFF)
set -u
source "$(dirname "$0")/lib.sh"
build=$2
python_built=$3

cmake --install "$build" --prefix "$tmp/first" > "$tmp/install.txt" 2>&1
check "cmake --install into a temporary prefix" $?
mv "$tmp/first" "$tmp/moved"
p="$tmp/moved"
for f in bin/docksim share/docksim/scenarios/paper-2d.yaml share/docksim/assets/vehicles/deepleng.yaml \
         share/docksim/assets/policies/paper-2d-ppo.npz share/docksim/configs/ppo.yaml \
         share/docksim/tools/plot_learning_curves.py share/docksim/tools/plot_timeseries.py; do
  [ -e "$p/$f" ]
  check "installed $f" $?
done

mkdir -p "$tmp/elsewhere" && cd "$tmp/elsewhere"
"$p/bin/docksim" run --episodes 2 --out "$tmp/elsewhere/run" > "$tmp/run.txt" 2>&1
check "the moved docksim runs its default scenario from another directory" $?
grep -qF "\"scenario\": \"$p/share/docksim/scenarios/paper-2d.yaml\"" "$tmp/elsewhere/run/summary.json"
check "the default scenario is the installed one (not the source tree's)" $?
grep -qF "$root" "$tmp/elsewhere/run/summary.json"
[ $? -ne 0 ]
check "nothing in the run names the source tree" $?
"$p/bin/docksim" report "$tmp/elsewhere/run" > "$tmp/report.txt" 2>&1 && [ -s "$tmp/elsewhere/run/figures/timeseries_state.png" ]
check "the moved docksim's report finds its plot scripts" $?

case "$python_built" in ON|on|1|TRUE|true|YES|yes) python_built=ON ;; esac
if [ "$python_built" = ON ]; then
  site="$p/lib/python3/dist-packages"
  out=$(cd "$tmp/elsewhere" && PYTHONPATH="$site" /usr/bin/python3 -c \
    'import docksim, docksim._paths as p; print(docksim.__file__); print(p.data_dir()); print(p.cli_path())' 2>&1)
  check "python3 -c 'import docksim' from the moved prefix ($out)" $?
  [ "$out" = "$site/docksim/__init__.py
$p/share/docksim
$p/bin/docksim" ]
  check "the installed package uses the prefix's data and CLI (got: $out)" $?
fi
finish "install tests"
