#!/usr/bin/env bash
# The stops of a run through the real binary (solver/simulation.hpp, app/run_command.cpp):
#  1 energy limit: elastic-bar with energy_error_limit = 1e-9 (its SPH energy error passes
#    that in the first cycles) stops: exit 3, listing ends "ERROR TERMINATION: energy balance
#    ...", summary.json says ERROR, and the last output is the failed state: result.pvd's last
#    time and glstat.csv's last row are the stop time (summary end_time_s).
#  2 time-step floor, action "erode": the 800 m/s impact of unstable_run.sh, which stops there
#    with "stop", now erodes the controlling particles (each listed), books their energy as
#    eroded and ends normally.
set -u
export OMP_WAIT_POLICY=PASSIVE  # one thread each; no spinning on the shared CI cores
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check_last_output() {  # DIR: pvd and glstat end at summary's end time
  /usr/bin/python3 - "$1" <<'PY'
import json, os, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
sets = list(ET.parse(os.path.join(d, "result.pvd")).getroot().iter("DataSet"))
assert sets and all(os.path.exists(os.path.join(d, x.get("file"))) for x in sets)
t_pvd = float(sets[-1].get("timestep"))
rows = [r for r in open(os.path.join(d, "glstat.csv")).read().splitlines() if r and r[0].isdigit()]
t_glstat = float(rows[-1].split(",")[0])
t = s["end_time_s"]
assert abs(t_pvd - t) <= 1e-12 * max(t, 1e-30) and abs(t_glstat - t) <= 1e-9 * t, (t_pvd, t_glstat, t)
print(f"ok   last output at the stop: pvd {t_pvd:.6e} s, glstat {t_glstat:.6e} s, summary {t:.6e} s")
PY
}

# 1 energy limit
sed -e 's/^cfl = 0.3/cfl = 0.3\nenergy_error_limit = 1e-9/' "$src/examples/elastic-bar.toml" > "$tmp/energy.toml"
"$bin" run "$tmp/energy.toml" --out "$tmp/energy" --quiet --threads 1 > "$tmp/stdout" 2>&1
rc=$?
[ $rc -eq 3 ] || { echo "FAIL: energy limit: exit code $rc, expected 3"; fail=1; }
last=$(tail -1 "$tmp/energy/listing.txt")
case "$last" in
  "ERROR TERMINATION: energy balance at t = "*"exceeds energy_error_limit"*) echo "ok   listing: $last" ;;
  *) echo "FAIL: energy limit: listing ends with '$last'"; fail=1 ;;
esac
grep -q '"termination": "ERROR"' "$tmp/energy/summary.json" || { echo "FAIL: summary not ERROR"; fail=1; }
check_last_output "$tmp/energy" || fail=1

# 2 time-step floor, erode
sed -e 's/velocity = \[10.0\]/velocity = [800.0]/' \
    -e 's/^cfl = 0.3/cfl = 0.3\nmin_time_step = 5.0e-8\nmin_time_step_action = "erode"\nenergy_error_limit = 0.0/' \
    -e 's/^end_time = .*/end_time = 2.0e-5/' \
  "$src/examples/elastic-bar.toml" > "$tmp/erode.toml"
"$bin" run "$tmp/erode.toml" --out "$tmp/erode" --quiet --threads 1 > "$tmp/stdout2" 2>&1
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: erode: exit code $rc, expected 0"; tail -3 "$tmp/erode/listing.txt"; fail=1; }
n=$(grep -c "eroded: stable dt" "$tmp/erode/listing.txt")
[ "$n" -gt 0 ] && echo "ok   erode: $n particles eroded by the time-step floor, each listed" \
  || { echo "FAIL: erode: no erosion listed"; fail=1; }
/usr/bin/python3 - "$tmp/erode" <<'PY' || fail=1
import json, os, sys
s = json.load(open(os.path.join(sys.argv[1], "summary.json")))
assert s["termination"] == "NORMAL" and s["energy"]["eroded_J"] > 0.0, s["energy"]
print(f"ok   erode: eroded energy {s['energy']['eroded_J']:.4g} J/m2 booked, energy error {s['energy']['relative_error']:.2e}")
PY
[ $fail -eq 0 ] && echo "passed" || echo "failed"
exit $fail
