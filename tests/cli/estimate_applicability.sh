#!/usr/bin/env bash
# `bastion estimate` says where a formula does not apply: a charge in air gets no TM 5-855-1
# ground shock (it used to get the soil formula with rho c = 0); a buried charge still does.
set -eu
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/air.toml" <<'TOML'
[run]
dimension = 2
axisymmetric = true
end_time = 1e-5
[materials.air]
preset = "AIR"
[materials.TNT]
preset = "TNT"
[[bodies]]
name = "air"
material = "air"
spacing = 0.02
shape = { type = "box", min = [0.0, -0.5], max = [0.5, 0.5] }
[[charges]]
name = "c"
material = "TNT"
mass = 0.1
shape = "sphere"
center = [0.0, 0.0]
spacing = 0.01
[[gauges]]
name = "g"
position = [0.3, 0.0]
TOML
"$bin" estimate "$tmp/air.toml" > "$tmp/air.out"
grep -q "TM 5-855-1 peak particle velocity: not applicable: the charge lies in air" "$tmp/air.out" || { cat "$tmp/air.out"; exit 1; }
if grep -q "f = 1, n =" "$tmp/air.out"; then echo "a formula value for a charge in air"; cat "$tmp/air.out"; exit 1; fi
"$bin" estimate "$src/examples/charge-in-soil.toml" --set 'bodies[soil].spacing=0.04' > "$tmp/soil.out"
grep -q "at gauge side_0.6m (R = 0.6 m): TM 5-855-1 peak particle velocity, f = 1, n = 2.75 = 15.63 m/s" "$tmp/soil.out" || { cat "$tmp/soil.out"; exit 1; }
if grep -q "not applicable" "$tmp/soil.out"; then cat "$tmp/soil.out"; exit 1; fi
