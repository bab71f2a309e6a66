#!/usr/bin/env bash
# Distributed speed (issue 15; docs/scaling.md): the 3D RHT quarter model of
# tests/data/mpi/quarter-blast-3d.toml at spacing DP (0.00095 m: 1.0e6 particles), run for 4
# and for 16 cycles in each configuration (ranks x threads); the cost per cycle is the wall-time
# difference over 12, so start-up and output drop out; and the 16 cycles' steps alone, from the
# listing's split of the steps by phase. Also prints each rank's share (listing).
#   bench/mpi_speed.sh [BUILD_MPI_DIR] [DP] [CONFIGS]   CONFIGS: "ranks,threads ..." (default "1,1 1,2 2,1")
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build-mpi}" && pwd); dp=${2:-0.00095}; configs=${3:-"1,1 1,2 2,1"}
scen="$root/tests/data/mpi/quarter-blast-3d.toml"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
wall() {  # ranks threads cycles -> seconds
  local t0 t1
  t0=$(date +%s.%N)
  mpirun -np "$1" --oversubscribe --allow-run-as-root -x OMP_NUM_THREADS="$2" -x OMP_WAIT_POLICY=PASSIVE \
    "$build/bastion" run "$scen" --out "$tmp/run" --quiet --set "bodies[0].spacing=$dp" --set "run.max_cycles=$3" \
    --set run.output_interval=1.0 > "$tmp/log" 2>&1 || { echo "run failed: $(tail -3 "$tmp/log")" >&2; exit 1; }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc
}
base=""; base_steps=""
for c in $configs; do
  r=${c%,*}; t=${c#*,}
  a=$(wall "$r" "$t" 4); b=$(wall "$r" "$t" 16)
  per=$(echo "scale=3; ($b - $a) / 12" | bc)
  [ -z "$base" ] && base=$per
  echo "$r rank(s) x $t thread(s): $per s per cycle ($(echo "scale=2; $base / $per" | bc) x the first configuration)"
  # The 16-cycle run's steps alone (the listing's split by phase; the slowest rank's), without
  # the set-up and the output: the steadier figure on a shared machine.
  steps=$(grep -o 'steps [0-9.]* s:' "$tmp/run/listing.txt" | awk '{print $2}' | sort -g | tail -1)
  [ -z "$base_steps" ] && base_steps=$steps
  echo "    steps of the 16 cycles: $steps s ($(echo "scale=2; $base_steps / $steps" | bc) x the first configuration)"
  grep 'steps .* s: neigh' "$tmp/run/listing.txt" | sed 's/^/    /'
  grep '^rank.*owned' "$tmp/run/listing.txt" | sed 's/^/    /'
  grep -m1 'particles,' "$tmp/run/listing.txt" | sed 's/^/    /'
done
