#!/usr/bin/env bash
# Every scenario in examples/ passes `bastion check` (reads, builds, stable dt, a probe of its
# first cycles) without a warning, and `bastion estimate` (engineering formulas for it).
# The examples' physics is tested at coarse resolution by tests/verification/.
set -u
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1  # the probes of check: no spinning threads on shared cores
bin=$1; src=$2
# The sanitizer build (tests/CMakeLists.txt) caps the probe at a few cycles: each example's step
# is still reached under ASan, and the full probe's stability check runs in the default suite.
probe=()
[ -n "${BASTION_CHECK_PROBE_CYCLES:-}" ] && probe=(--probe-cycles "$BASTION_CHECK_PROBE_CYCLES")
fail=0; n=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# Examples that start from another example's end state ([run] start_from, whose run takes an
# hour): checked from a short coarse run of the scenario that makes that state.
declare -A PRODUCER=([seed001/explosion-case-a.toml]="seed001/dam-head.toml --set bodies[dam].spacing=0.75 --set run.end_time=2e-5")
for f in "$src"/examples/*.toml "$src"/examples/*/*.toml; do
  n=$((n+1))
  rel=${f#"$src"/examples/}
  from=()
  if [ -n "${PRODUCER[$rel]:-}" ]; then
    read -r -a cmd <<< "${PRODUCER[$rel]}"
    if ! "$bin" run "$src/examples/${cmd[0]}" "${cmd[@]:1}" --out "$tmp/from" --quiet > "$tmp/from.log" 2>&1; then
      echo "FAIL $rel: the run that makes its start state failed: $(tail -3 "$tmp/from.log")"; fail=$((fail+1)); continue
    fi
    from=(--set "run.start_from=$tmp/from/checkpoint.bcp")
  elif grep -q '^start_from' "$f"; then
    echo "FAIL $rel: starts from another run's state, but no PRODUCER here makes it"; fail=$((fail+1)); continue
  fi
  if grep -q '^\[study\]' "$f"; then  # a study file: every case reads and builds
    if out=$("$bin" study --check "$f" 2>&1); then echo "ok   ${f#"$src"/examples/}: $(echo "$out" | head -1)"
    else echo "FAIL ${f#"$src"/examples/}: $out"; fail=$((fail+1)); fi
    continue
  fi
  if out=$("$bin" check "${probe[@]}" "${from[@]}" "$f" 2>&1) && est=$("$bin" estimate "${from[@]}" "$f" 2>&1); then
    echo "ok   ${f#"$src"/examples/}: $(echo "$out" | grep 'initial stable time step' | head -1)"
    # The examples are plausible: no material or output-size warning (app/material_echo.hpp).
    if echo "$out" | grep -q '^warning'; then
      echo "FAIL ${f#"$src"/examples/}: $(echo "$out" | grep '^warning')"; fail=$((fail+1))
    fi
  else
    echo "FAIL ${f#"$src"/examples/}: $out ${est:-}"; fail=$((fail+1))
  fi
done
# The buried charge: TM 5-855-1 at its FE gauge 1.0 m away, n = 3 (analysis_formulas_test).
if ! "$bin" estimate "$src/examples/charge-in-soil.toml" | grep -q "fe_side_1.0m (R = 1 m): TM 5-855-1 peak particle velocity, f = 1, n = 3 = 3.044 m/s"; then
  echo "FAIL estimate of charge-in-soil.toml"; fail=$((fail+1))
fi
echo "$((n-fail)) passed, $fail failed"
[ $fail -eq 0 ]
