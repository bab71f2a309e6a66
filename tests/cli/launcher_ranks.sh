#!/usr/bin/env bash
# A bastion built without MPI, started by mpirun as one of several ranks (the launcher's
# OMPI_COMM_WORLD_SIZE / PMI_SIZE), refuses to run: each copy would run the whole model into
# the same folder. Exit 2, a message naming the fix, nothing written; one rank runs as usual.
set -u
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
bin=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }
for var in OMPI_COMM_WORLD_SIZE PMI_SIZE; do
  env "$var=2" "$bin" run "$src/examples/sod.toml" --out "$tmp/two" --quiet > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ $rc -eq 2 ] && grep -q "built without MPI" "$tmp/err" && [ ! -e "$tmp/two" ]; then
    echo "ok   $var=2: exit 2, nothing written: $(head -c 120 "$tmp/err")"
  else bad "$var=2: exit $rc, $(cat "$tmp/err"), folder: $(ls "$tmp")"; fi
done
OMPI_COMM_WORLD_SIZE=1 "$bin" run "$src/examples/sod.toml" --out "$tmp/one" --quiet --set run.end_time=1e-3 > /dev/null 2>&1 &&
  [ -f "$tmp/one/summary.json" ] && echo "ok   one rank runs" || bad "one rank did not run"
exit $fail
