#!/usr/bin/env python3
"""The start_from scenario B2 of tests/cli/start_from.sh and tests/mpi/run_ranks.sh:
tests/data/restart/mixed.toml with its rigid square and contact removed, started from CHECKPOINT,
with a TNT charge in the struck face, a gauge above it, a shorter end time and other outputs.
Usage: start_from_b2.py MIXED_TOML OUT_TOML CHECKPOINT"""
import re
import sys

mixed, out, checkpoint = sys.argv[1:4]
s = open(mixed).read()
s = re.sub(r"\[\[rigid_bodies\]\].*?(?=\[\[gauges\]\])", "", s, flags=re.S)  # the square and its contact
s = s.replace("checkpoint_interval = 2.0e-5", f'start_from = "{checkpoint}"')
s = s.replace("end_time = 1.2e-4", "end_time = 2.0e-5").replace("output_interval = 3.0e-5", "output_interval = 1.0e-5")
s += '''
[materials.TNT]
preset = "TNT"

[[charges]]
name = "charge"
material = "TNT"
mass = 0.2
shape = "sphere"
center = [0.0, 0.036]
spacing = 0.002

[[gauges]]
name = "above_charge"
position = [0.004, 0.03]
'''
open(out, "w").write(s)
