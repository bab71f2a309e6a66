#!/usr/bin/env bash
# The exit-code table of README.md ("Exit codes"), one row each: every command, every kind of
# bad input, through the real binary (app/exit_codes.hpp). Rows whose case lives in another
# test say where. `material --plot` and `plot` run from a folder other than the source folder.
set -u
export OMP_WAIT_POLICY=PASSIVE
bin=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp"  # not the source folder
fail=0; n=0
sod="$src/examples/sod.toml"
short=(--set run.end_time=0.002)
row() {  # WANT "what" CMD...: run CMD, expect exit WANT
  local want=$1 what=$2; shift 2
  n=$((n+1))
  "$@" >"$tmp/o" 2>"$tmp/e"
  local rc=$?
  if [ $rc -eq "$want" ]; then echo "ok   $rc  $what"
  else echo "FAIL $what: exit $rc, expected $want: $(head -c 300 "$tmp/e")"; fail=$((fail+1)); fi
}
has() {  # TEXT: the last row's stderr (or stdout) holds TEXT
  grep -qF -- "$1" "$tmp/e" "$tmp/o" || { echo "FAIL: message lacks '$1': $(head -c 300 "$tmp/e")"; fail=$((fail+1)); }
}

# Every command
row 0 "no command: the help" "$bin"
row 0 "--help" "$bin" --help
row 0 "help" "$bin" help
row 0 "help run" "$bin" help run; has "--restart"
row 0 "--version" "$bin" --version
row 2 "unknown command" "$bin" frob; has "frob"
row 2 "unknown option" "$bin" run "$sod" --bogus; has "--bogus"
row 2 "missing argument" "$bin" run
row 2 "option value out of range" "$bin" run "$sod" --threads 0
row 2 "scenario file missing" "$bin" check "$tmp/none.toml"; has "none.toml"

# run
row 0 "run: normal termination" "$bin" run "$sod" --out "$tmp/sod" --quiet "${short[@]}"
row 2 "run: bad key (nothing written)" "$bin" run "$src/tests/data/malformed/unknown_key.toml" --out "$tmp/bad" --quiet
[ ! -e "$tmp/bad" ] || { echo "FAIL: bad key wrote $tmp/bad"; fail=$((fail+1)); }
row 2 "run: bad --set" "$bin" run "$sod" --out "$tmp/bad" --quiet --set run.end_tme=1
mkdir -p "$tmp/mine"; echo "my notes" > "$tmp/mine/notes.txt"
row 2 "run: --out a folder of other files" "$bin" run "$sod" --out "$tmp/mine" --quiet "${short[@]}"; has "not a results folder"
[ "$(ls "$tmp/mine")" = "notes.txt" ] || { echo "FAIL: the refused folder was changed"; fail=$((fail+1)); }
row 2 "run: --restart from a file that is not a checkpoint" "$bin" run "$sod" --restart "$tmp/mine/notes.txt" --out "$tmp/sod" --quiet
cat > "$tmp/rigid.toml" <<'TOML'
[run]
dimension = 2
end_time = 1e-3
[materials.steel]
preset = "STEEL-4340"
[[rigid_bodies]]
name = "p"
material = "steel"
mesh = { type = "ogive", diameter = 0.02, crh = 3.0, length = 0.1, size = 0.005, tip = [0.0, 0.0] }
TOML
row 3 "run: invalid initial state (nothing limits dt)" "$bin" run "$tmp/rigid.toml" --out "$tmp/rigid" --quiet
sed -e 's/^cfl = 0.3/cfl = 0.3\nenergy_error_limit = 1e-9/' "$src/examples/elastic-bar.toml" > "$tmp/energy.toml"
row 3 "run: numerical failure (energy limit; more in run_stops.sh, unstable_run.sh)" "$bin" run "$tmp/energy.toml" --out "$tmp/energy" --quiet --threads 1
row 4 "run: output cannot be written (more: disk_full.sh)" "$bin" run "$sod" --out "$tmp/mine/notes.txt/out" --quiet "${short[@]}"
"$bin" run "$sod" --out "$tmp/int" --quiet --threads 1 --set 'bodies[left].spacing=0.0001' --set 'bodies[right].spacing=0.0008' >/dev/null 2>&1 &
pid=$!; sleep 1; kill -INT $pid; wait $pid; rc=$?; n=$((n+1))
if [ $rc -eq 130 ]; then echo "ok   130  run: SIGINT (SIGTERM 143: restart.sh)"; else echo "FAIL run: SIGINT: exit $rc, expected 130"; fail=$((fail+1)); fi

# check, estimate
row 0 "check: passed" "$bin" check "$sod"
row 2 "check: bad key" "$bin" check "$src/tests/data/malformed/unknown_key.toml"
row 3 "check: invalid initial state" "$bin" check "$tmp/rigid.toml"
row 2 "check: [fragments] supports names no axis" "$bin" check "$src/examples/seed001/cube-blast.toml" --probe-cycles 0 --set 'fragments.supports=["w"]'; has "fragments.supports"
row 0 "estimate: done" "$bin" estimate "$src/examples/charge-in-soil.toml" --set 'bodies[soil].spacing=0.04'
row 2 "estimate: bad key" "$bin" estimate "$src/tests/data/malformed/unknown_key.toml"

# material
row 0 "material --list" "$bin" material --list
row 0 "material: driven, --plot from another folder" "$bin" material STEEL-4340 --to -0.01 --steps 50 --out "$tmp/m.csv" --plot "$tmp/m.png"
[ -s "$tmp/m.png" ] || { echo "FAIL: no $tmp/m.png"; fail=$((fail+1)); }
row 2 "material: unknown preset" "$bin" material STEEL --out "$tmp/m.csv"; has "unknown preset"
row 2 "material: no --out" "$bin" material STEEL-4340
row 2 "material: bad --path" "$bin" material STEEL-4340 --path bogus --out "$tmp/m.csv"
row 4 "material: --out cannot be written" "$bin" material STEEL-4340 --to -0.01 --steps 5 --out "$tmp/mine/notes.txt/m.csv"
row 2 "material: bad --set" "$bin" material STEEL-4340 --set strength.nope=1 --out "$tmp/m.csv"

# study (normal end and case reports: study_and_plot.sh)
cat > "$tmp/study.toml" <<TOML
[study]
base = "$sod"
out = "$tmp/study"
set = ["run.end_time=0.002"]
[[cases]]
name = "a"
[[cases]]
name = "unstable"
set = ["run.energy_error_limit=1e-14", "run.energy_reference_cycle=0"]
TOML
row 3 "study: a case failed numerically" "$bin" study "$tmp/study.toml" --no-plots
sed -i 's/energy_error_limit=1e-14/end_tme=1/' "$tmp/study.toml"
row 2 "study: a case names a missing key" "$bin" study "$tmp/study.toml" --no-plots
head -6 "$tmp/study.toml" > "$tmp/study_ok.toml"  # [study] and case a only
row 0 "study: every case ended normally" "$bin" study "$tmp/study_ok.toml" --no-plots
row 2 "study: file missing" "$bin" study "$tmp/none.toml"
row 2 "check of a study file: names bastion study" "$bin" check "$tmp/study_ok.toml"; has "bastion study --check"
row 2 "run of a study file (nothing written)" "$bin" run "$tmp/study_ok.toml" --out "$tmp/wrong"; has "study file"
[ ! -e "$tmp/wrong" ] || { echo "FAIL: run of a study file wrote $tmp/wrong"; fail=$((fail+1)); }

# keys
row 0 "keys: the tables" "$bin" keys
row 0 "keys run" "$bin" keys run; has "end_time"
row 0 "keys eos jwl" "$bin" keys eos jwl
row 2 "keys: unknown table" "$bin" keys rnu; has "run"

# plot
row 0 "plot: a run's folder, from another folder" "$bin" plot "$tmp/sod" --out "$tmp/plots"
row 2 "plot: not a results folder" "$bin" plot "$tmp/mine"; has "not a results folder"
row 2 "plot: folder missing" "$bin" plot "$tmp/none"

echo "$((n - fail)) of $n rows passed"
[ $fail -eq 0 ]
