#!/usr/bin/env bash
# [fragments] across a restart (the cube example at 40 mm concrete, 15 mm sand, to 0.15 ms): a
# run killed (SIGKILL) after its first checkpoint and restarted from it writes the same
# damage_history.csv, byte for byte, and the same fragments in summary.json as the run straight
# through (the history before the checkpoint lives only in the checkpoint).
set -u
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export OMP_NUM_THREADS=1
sets=(--set bodies[cube].spacing=0.04 --set bodies[stemming].spacing=0.015 --set run.end_time=1.5e-4
      --set run.checkpoint_interval=5e-5 --set run.history_interval=5e-6)
scen="$src/examples/seed001/cube-blast.toml"
"$bin" run "$scen" "${sets[@]}" --out "$tmp/straight" --quiet > "$tmp/straight.log" 2>&1 || { echo "FAIL straight run"; cat "$tmp/straight.log"; exit 1; }
"$bin" run "$scen" "${sets[@]}" --out "$tmp/cut" --quiet > /dev/null 2>&1 &
pid=$!
while [ ! -e "$tmp/cut/checkpoint.bcp" ] && kill -0 $pid 2> /dev/null; do sleep 0.01; done
kill -KILL $pid 2> /dev/null; wait $pid 2> /dev/null
[ -e "$tmp/cut/checkpoint.bcp" ] || { echo "FAIL no checkpoint before the kill"; exit 1; }
[ ! -e "$tmp/cut/summary.json" ] || { echo "FAIL the killed run finished before the kill"; exit 1; }
"$bin" run "$scen" "${sets[@]}" --out "$tmp/cut" --restart "$tmp/cut/checkpoint.bcp" --quiet > "$tmp/restart.log" 2>&1 \
  || { echo "FAIL restart"; cat "$tmp/restart.log"; exit 1; }
cmp "$tmp/straight/damage_history.csv" "$tmp/cut/damage_history.csv" || { echo "FAIL damage histories differ"; exit 1; }
/usr/bin/python3 - "$tmp/straight/summary.json" "$tmp/cut/summary.json" "$tmp/cut/damage_history.csv" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(p))["fragments"] for p in sys.argv[1:3])
assert a == b, (a, b)
rows = [l for l in open(sys.argv[3]) if l[0].isdigit() or l[0] == '-']
assert len(rows) > 25 and float(rows[0].split(',')[0]) == 0.0, len(rows)  # rows from t = 0 on, before the checkpoint
assert 0.0 < a["broken_mass_fraction"] < 1.0 and a["fragments_whole_body"] >= 1, a
# The most broken section normal to x, y and z: partly broken at 0.15 ms, none broken through.
assert [s["normal"] for s in a["sections"]] == ["x", "y", "z"], a["sections"]
assert all(0.0 < s["broken_mass_fraction"] < 1.0 for s in a["sections"]) and a["broken_through"] is False, a["sections"]
print("ok: restarted damage history and fragments equal the straight run's:", len(rows), "rows, broken",
      a["broken_mass_fraction"])
PY
