#!/usr/bin/env bash
# [culvert] measurements across a restart (tests/data/restart/culvert.toml, a small culvert
# beside a charge): a run killed (SIGKILL) after its first checkpoint and restarted from it
# reports the same culvert peaks (the stress peak came before the checkpoint), times, places and damaged areas as the run straight through,
# and its final checkpoint is byte for byte the same (the monitor's peaks are in it).
set -u
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp "$src/tests/data/restart/culvert.toml" "$tmp/culvert.toml"
export OMP_NUM_THREADS=1
"$bin" run "$tmp/culvert.toml" --out "$tmp/straight" --quiet > "$tmp/straight.log" 2>&1 || { echo "FAIL straight run"; cat "$tmp/straight.log"; exit 1; }
"$bin" run "$tmp/culvert.toml" --out "$tmp/cut" --quiet > /dev/null 2>&1 &
pid=$!
while [ ! -e "$tmp/cut/checkpoint.bcp" ] && kill -0 $pid 2> /dev/null; do sleep 0.01; done
kill -KILL $pid 2> /dev/null; wait $pid 2> /dev/null
[ -e "$tmp/cut/checkpoint.bcp" ] || { echo "FAIL no checkpoint before the kill"; exit 1; }
"$bin" run "$tmp/culvert.toml" --out "$tmp/cut" --restart "$tmp/cut/checkpoint.bcp" --quiet > "$tmp/restart.log" 2>&1 \
  || { echo "FAIL restart"; cat "$tmp/restart.log"; exit 1; }
cmp -s "$tmp/straight/checkpoint.bcp" "$tmp/cut/checkpoint.bcp" || { echo "FAIL final checkpoints differ"; exit 1; }
/usr/bin/python3 - "$tmp/straight/summary.json" "$tmp/cut/summary.json" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(p))["culvert"] for p in sys.argv[1:3])
assert a == b, (a, b)
s = a["peak_horizontal_stress"]
assert s["time_s"] < 5e-3 and s["value_Pa"] < -1e7, s  # before the checkpoint: only the checkpoint carries it
print("ok: restarted culvert peaks equal the straight run's: stress", s["value_Pa"], "Pa at", s["time_s"], "s")
PY
