#!/usr/bin/env bash
# [run] start_from (issue 12 item 2): a scenario starts from another scenario's checkpoint,
# changed. A = tests/data/restart/mixed.toml (a rigid square strikes an SPH block tied to an FE
# slab). B1 keeps every body (of A without its tie): its first state equals that run's last
# (kinetic, internal and hourglass energy and momentum in glstat.csv to the printed 11 digits). B2 removes the square and
# its contact, adds a TNT charge (its own lattice, cut by the symmetry plane x = 0) at the
# struck face, a gauge, a shorter end time and other outputs: the carried block loses exactly
# the particles the charge overlaps, the square is gone, the charge detonates (GPa under it)
# and the run ends normally. A checkpoint of another dimension is refused (exit 2).
set -u
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { echo "ok   $*"; pass=$((pass + 1)); }
bad() { echo "FAIL: $*"; fail=$((fail + 1)); }
a="$src/tests/data/restart/mixed.toml"
"$bin" run "$a" --out "$tmp/A" --threads 1 --quiet > /dev/null 2>&1 || bad "run A"
ck="$tmp/A/checkpoint.bcp"

# B1: the same model without its tie (a tie is set up afresh on the carried state and binds
# with other weights), started from the end of such a run: energies and momentum carried exactly.
python3 - "$a" "$tmp/a1.toml" "$tmp/b1.toml" "$tmp/A1/checkpoint.bcp" <<'PY'
import sys
s = open(sys.argv[1]).read().replace('[[ties]]\nsph_body = "block"\npart = "slab"\nfaces = "ymax"\n', "")
open(sys.argv[2], "w").write(s)
s = s.replace("checkpoint_interval = 2.0e-5", f'start_from = "{sys.argv[4]}"').replace("end_time = 1.2e-4", "end_time = 1.0e-5")
open(sys.argv[3], "w").write(s)
PY
"$bin" run "$tmp/a1.toml" --out "$tmp/A1" --threads 1 --quiet > /dev/null 2>&1 || bad "run A1"
"$bin" run "$tmp/b1.toml" --out "$tmp/B1" --threads 1 --quiet > "$tmp/b1.out" 2>&1 || { bad "run B1"; cat "$tmp/b1.out"; }
python3 - "$tmp/A1/glstat.csv" "$tmp/B1/glstat.csv" <<'PY' && ok "B1 starts where A1 ended (energies and momentum)" || bad "B1 does not start where A1 ended"
import csv, sys
def rows(p):
    r = [l for l in open(p) if not l.startswith("#")]
    return list(csv.DictReader(r))
a, b = rows(sys.argv[1])[-1], rows(sys.argv[2])[0]
assert float(b["time"]) == 0.0, b["time"]
# Carried state: the same to the printed 11 digits. The contact potential is set up afresh
# (its node smoothing lengths from the carried particles), so it agrees to 1e-3 only.
for k, tol in [("kinetic", 0), ("internal", 0), ("hourglass", 0), ("momentum_x", 0), ("momentum_y", 0), ("contact", 1e-3)]:
    va, vb = float(a[k]), float(b[k])
    print(f"  {k}: A1 end {va:.10e}, B1 start {vb:.10e}")
    assert abs(va - vb) <= tol * abs(va), k
PY

# B2: square and contact removed, a charge in the struck face, a new gauge, other outputs.
python3 "$src/tests/data/restart/start_from_b2.py" "$a" "$tmp/b2.toml" "$ck"
"$bin" run "$tmp/b2.toml" --out "$tmp/B2" --threads 1 --quiet > "$tmp/b2.out" 2>&1 || { bad "run B2"; cat "$tmp/b2.out"; }
python3 - "$tmp/A" "$tmp/B2" <<'PY' && ok "B2: square removed, charge placed and detonated, block carried less the overlap" || bad "B2"
import json, sys, os
A, B = sys.argv[1], sys.argv[2]
sa, sb = json.load(open(os.path.join(A, "summary.json"))), json.load(open(os.path.join(B, "summary.json")))
lst = open(os.path.join(B, "listing.txt")).read()
print("  " + "\n  ".join(l for l in lst.splitlines() if l.startswith("start_from") or l.startswith("  ")))
assert sb["termination"] == "NORMAL", sb.get("error")
assert abs(sb["end_time_s"] - 2.0e-5) < 1e-12
nb = {b["name"]: b for b in sb["bodies"]}
na = {b["name"]: b for b in sa["bodies"]}
import re
m = re.search(r"SPH body block: (\d+) particles carried, (\d+) removed", lst)
assert m, "no carried/removed line"
carried, removed = int(m.group(1)), int(m.group(2))
assert removed > 0 and carried + removed == na["block"]["particles"], (carried, removed)
assert nb["block"]["particles"] == carried
assert nb["charge"]["particles"] > 0
assert "rigid square: not in this scenario, removed" in lst
assert os.path.exists(os.path.join(B, "gauge_above_charge.csv"))
assert not any(f.startswith("rigid_square") for f in os.listdir(B))
# The charge detonated: the block under it sees GPa (A's square gave under 0.3 GPa).
pk = sb["gauges"]["above_charge"]["pressure"]["peak"]
print(f"  peak pressure under the charge {pk:.3e} Pa (A's square at 'centre': {sa['gauges']['centre']['pressure']['peak']:.3e} Pa)")
assert pk > 1e9, pk
print(f"  block {carried} carried + {removed} removed = A's {na['block']['particles']}; charge {nb['charge']['particles']} particles")
PY

# start_from given on the command line with a relative path: the path is the shell's (relative
# to the current folder), not the scenario file's; the refusal of a missing one names it as typed.
python3 - "$a" "$tmp/a1.toml" "$tmp/sub/b4.toml" <<'PY'
import os, sys
os.makedirs(os.path.dirname(sys.argv[3]), exist_ok=True)
s = open(sys.argv[2]).read().replace("checkpoint_interval = 2.0e-5", "").replace("end_time = 1.2e-4", "end_time = 1.0e-5")
open(sys.argv[3], "w").write(s)
PY
( cd "$tmp" && "$bin" run sub/b4.toml --set "run.start_from='A1/checkpoint.bcp'" --out B4 --threads 1 --quiet ) > "$tmp/b4.out" 2>&1
if [ $? -eq 0 ] && grep -q "^start_from A1/checkpoint.bcp" "$tmp/B4/listing.txt"; then
  ok "--set run.start_from=A1/checkpoint.bcp read from the current folder (the scenario is in sub/)"
else bad "--set start_from relative to the cwd: $(cat "$tmp/b4.out")"; fi
( cd "$tmp" && "$bin" run sub/b4.toml --set "run.start_from='nowhere/checkpoint.bcp'" --out B5 --quiet ) > "$tmp/b5.out" 2>&1
rc=$?
if [ $rc -eq 2 ] && grep -q "^error: nowhere/checkpoint.bcp: checkpoint refused: cannot open the file" "$tmp/b5.out" && [ ! -e "$tmp/B5" ]; then
  ok "a missing start_from from --set refused as typed: $(head -1 "$tmp/b5.out")"
else bad "missing --set start_from: exit $rc, $(cat "$tmp/b5.out")"; fi

# A 3D scenario cannot start from a 2D checkpoint.
sed -e "s|^end_time|start_from = \"$ck\"\nend_time|" "$src/examples/sedov-3d.toml" > "$tmp/b3.toml"
"$bin" run "$tmp/b3.toml" --out "$tmp/B3" --quiet > "$tmp/b3.out" 2>&1
rc=$?
if [ $rc -eq 2 ] && grep -q "written by a 2D run, the scenario is 3D" "$tmp/b3.out" && [ ! -e "$tmp/B3" ]; then
  ok "checkpoint of another dimension refused: $(head -1 "$tmp/b3.out")"
else bad "3D from 2D: exit $rc, $(cat "$tmp/b3.out")"; fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
