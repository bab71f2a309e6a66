#!/usr/bin/env bash
# What `bastion check` predicts (app/check_estimates.hpp): the cycles, within a factor 1.5 of
# the run's on two cheap examples whose dt changes (sod, tnt-slab: the detonation shrinks dt);
# the output size, with a warning for an output_interval that gives too many frames; nothing
# written.
set -u
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
bin=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }
for ex in sod tnt-slab; do
  est=$("$bin" check "$src/examples/$ex.toml" | sed -n 's/^estimated cycles to end_time [^:]*: \([0-9]*\).*/\1/p')
  "$bin" run "$src/examples/$ex.toml" --out "$tmp/$ex" --quiet > /dev/null || bad "run $ex"
  act=$(sed -n 's/^\([0-9]*\) cycles, t = .*/\1/p' "$tmp/$ex/listing.txt")
  if /usr/bin/python3 -c "import sys; r = $est / $act; sys.exit(0 if 1 / 1.5 <= r <= 1.5 else 1)"; then
    echo "ok   $ex: check estimated $est cycles, the run took $act"
  else bad "$ex: check estimated $est cycles, the run took $act"; fi
done
# 1.4e-4 s every 1e-7 s: 1401 frames, warned; the example's own 8 frames are not.
cd "$tmp"
"$bin" check "$src/examples/elastic-bar.toml" --set run.output_interval=1e-7 > "$tmp/many" || bad "check exit"
grep -q "^warning: 1401 frames" "$tmp/many" && echo "ok   $(grep '^warning' "$tmp/many")" || { bad "no frame warning"; cat "$tmp/many"; }
"$bin" check "$src/examples/elastic-bar.toml" > "$tmp/few"
grep -q "^estimated output: 8 frames x" "$tmp/few" && ! grep -q "^warning" "$tmp/few" && echo "ok   $(grep '^estimated output' "$tmp/few")" ||
  { bad "example's own output"; cat "$tmp/few"; }
# Individual time steps: the probe and the run report the share of particle-steps evaluated.
"$bin" check "$src/examples/sod.toml" --set sph.individual_steps=8 > "$tmp/indiv"
grep -qE "^individual time steps \(at most 8 steps held\): [0-9]+ particle evaluations in [0-9]+ particle-steps .* in the probe$" "$tmp/indiv" &&
  echo "ok   $(grep '^individual' "$tmp/indiv")" || { bad "check: no individual steps line"; cat "$tmp/indiv"; }
"$bin" run "$src/examples/sod.toml" --out "$tmp/sod8" --quiet --set sph.individual_steps=8 > /dev/null || bad "run sod8"
/usr/bin/python3 - "$tmp/sod8/summary.json" <<'PY' && echo "ok   summary.json individual_steps" || bad "summary.json individual_steps"
import json, sys
s = json.load(open(sys.argv[1]))["individual_steps"]
assert s["limit"] == 8 and 0 < s["evaluations"] < s["particle_steps"] and abs(s["share"] - s["evaluations"] / s["particle_steps"]) < 1e-12, s
PY
rm -rf "$tmp/indiv" "$tmp/sod8"
[ -z "$(ls "$tmp" | grep -v '^many$\|^few$\|^sod$\|^tnt-slab$')" ] || bad "check wrote $(ls "$tmp")"
exit $fail
