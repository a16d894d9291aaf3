# Shared by the CLI test scripts (source it after `set -u`; $1 of the script is the repo root):
# sets root, bin (the docksim binary from $DOCKSIM) and tmp (removed at exit), and the helpers
# check, expect_error, expect_status and finish.
root=$1
bin=${DOCKSIM:?set DOCKSIM to the docksim binary}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # check NAME CONDITION-EXIT-CODE
  if [ "$2" = 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi
}
# expect_error NAME EXPECTED_TEXT CMD...: exit status 2 and the text on stderr
expect_error() { expect_status 2 "$@"; }
# expect_status STATUS NAME EXPECTED_TEXT CMD...: that exit status and the text on stderr
expect_status() {
  local want=$1 name=$2 text=$3; shift 3
  "$@" > "$tmp/out.txt" 2> "$tmp/err.txt"
  local rc=$?
  if [ $rc -ne "$want" ]; then echo "FAIL: $name: exit status $rc, expected $want"; cat "$tmp/err.txt"; fail=$((fail + 1)); return; fi
  if ! grep -qF -- "$text" "$tmp/err.txt"; then
    echo "FAIL: $name: stderr lacks '$text':"; cat "$tmp/err.txt"; fail=$((fail + 1)); return
  fi
  pass=$((pass + 1))
}
finish() {  # finish LABEL: the summary line; the exit status is 0 only if nothing failed
  echo "$1: $pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
