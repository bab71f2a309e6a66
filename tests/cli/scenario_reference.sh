#!/usr/bin/env bash
# One schema, three views (issue 14): docs/scenario-reference.md is `bastion keys --markdown`
# (regenerate with `make reference-docs`); `bastion keys run` lists [run] with units and
# defaults; and every example and test scenario passes `bastion check` in strict mode, where the
# code reading a key (or a table) the schema does not declare is an internal error: the
# reference covers every key the code reads.
set -u
bin=$1; src=$2
fail=0
if ! diff <("$bin" keys --markdown) "$src/docs/scenario-reference.md" >/tmp/scenario_reference_diff.$$ 2>&1; then
  echo "FAIL docs/scenario-reference.md is stale: run 'make reference-docs'"; head -20 /tmp/scenario_reference_diff.$$; fail=1
fi
rm -f /tmp/scenario_reference_diff.$$
keys=$("$bin" keys run)
for re in '^  end_time +number +s +required ' '^  cfl +number +- +0\.3 +\[0\.001, 1\]; ' '^  output_interval +number +s +\(end_time / 10\)'; do
  printf '%s\n' "$keys" | grep -qE -- "$re" || { echo "FAIL 'bastion keys run' lacks /$re/"; fail=1; }
done
"$bin" keys eos jwl | grep -qE '^  detonation_velocity +number +m/s' || { echo "FAIL 'bastion keys eos jwl'"; fail=1; }
"$bin" keys rnu >/dev/null 2>/tmp/keys_err.$$; rc=$?
{ [ $rc -eq 2 ] && grep -qF "did you mean 'run'" /tmp/keys_err.$$; } || { echo "FAIL 'bastion keys rnu': exit $rc, $(cat /tmp/keys_err.$$)"; fail=1; }
rm -f /tmp/keys_err.$$
n=0
for f in "$src"/examples/*.toml "$src"/examples/*/*.toml $(find "$src/tests/data" -name '*.toml' | sort); do
  grep -q '^\[study\]' "$f" && continue  # study files: examples_check.sh
  n=$((n+1))
  out=$(BASTION_SCHEMA_STRICT=1 "$bin" check --probe-cycles 0 "$f" 2>&1)  # keys are read at build: no probe
  if printf '%s\n' "$out" | grep -q 'internal:'; then
    echo "FAIL ${f#"$src"/}: $(printf '%s\n' "$out" | grep 'internal:' | head -3)"; fail=1
  fi
done
echo "$n scenarios checked in strict mode"
[ $fail -eq 0 ] && echo "ok: reference current, keys listed, every key read is declared"
exit $fail
