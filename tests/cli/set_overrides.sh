#!/usr/bin/env bash
# `--set KEY=VALUE` on run, check and estimate: the override reaches the model (end time, a
# body's spacing by index and by name), listing.txt and summary.json record it; an unknown key,
# a wrong type, a bad index: exit 2, the key named, nothing written.
set -eu
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sod="$src/examples/sod.toml"
"$bin" run "$sod" --out "$tmp/a" --threads 1 --quiet --set run.end_time=0.01 --set 'bodies[right].spacing=0.0225' > "$tmp/out"
grep -q "override --set run.end_time=0.01" "$tmp/a/listing.txt"
/usr/bin/python3 - "$tmp/a/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["overrides"] == ["run.end_time=0.01", "bodies[right].spacing=0.0225"], s["overrides"]
assert abs(s["end_time_s"] - 0.01) < 1e-12, s["end_time_s"]
# sod: right 0.5 m at 0.0225 instead of 0.01125: 22 particles instead of 45
right = [b for b in s["bodies"] if b["name"] == "right"][0]
assert right["particles"] == 22, right
PY
"$bin" check "$sod" --set 'bodies[0].spacing=0.0028125' | grep -q "override --set bodies\[0\].spacing"
"$bin" check "$sod" --set 'bodies[0].spacing=0.0028125' | grep -Eq "body left .* 178 particles"
"$bin" estimate "$sod" --set run.end_time=0.01 > /dev/null
expect_error() {  # args: expected text, then --set values
  local want=$1; shift
  local args=()
  for s in "$@"; do args+=(--set "$s"); done
  set +e
  "$bin" run "$sod" --out "$tmp/bad" --quiet "${args[@]}" 2> "$tmp/err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "expected exit 2 for $*, got $rc"; cat "$tmp/err"; exit 1; }
  grep -qF -- "$want" "$tmp/err" || { echo "expected '$want' in:"; cat "$tmp/err"; exit 1; }
  [ ! -e "$tmp/bad" ] || { echo "output written for $*"; exit 1; }
}
expect_error "key 'run.end_tme': unknown key" run.end_tme=0.01
expect_error "key 'run.end_time': found a string" run.end_time=soon
expect_error "key 'bodies[7]': index out of range" 'bodies[7].spacing=0.01'
expect_error "no [[bodies]] with name = \"rock\"" 'bodies[rock].spacing=0.01'
expect_error "key 'bodies[1].spacng': unknown key" 'bodies[1].spacng=0.01'
expect_error "expected KEY=VALUE" spacing
expect_error "is not a TOML value" 'bodies[0].shape.min=[0,'
