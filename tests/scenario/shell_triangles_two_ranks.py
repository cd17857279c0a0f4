#!/usr/bin/env python3
"""Triangles (3-vertex DMPlex cells) on 2 ranks: the shell scene with a triangle plate finishes
(the old a,b,c,c storage gave PTScotch an asymmetric cell graph and the run hung in
DMPlexDistribute) and its summary.json point_displacements match the 1-rank run to round-off."""
import json
import os
import shutil
import sys

from _scenario_common import parse_arguments, run_undex

# A clamped, impulsively loaded elastoplastic triangle plate; rate-independent J2, so that the
# rank-order round-off is not amplified by the Cowper-Symonds factor at zero strain rate.
OPTIONS = ["-scene", "shell", "-shell_plate_size", "0.5,0.5", "-shell_plate_cells", "10,10",
           "-shell_plate_elements", "triangle", "-shell_part_plate_thickness", "0.005",
           "-shell_initial_velocity", "0,0,40", "-shell_pressure", "1e5",
           "-shell_pressure_history", "exponential", "-shell_pressure_time", "1e-4",
           "-shell_bc_edge_xmin", "clamped", "-shell_bc_edge_xmax", "clamped",
           "-shell_bc_edge_ymin", "clamped", "-shell_bc_edge_ymax", "clamped",
           "-material_steel_rate_law", "none", "-end_time", "1e-3"]
TOLERANCE = 1e-12  # relative; measured about 2e-16

args = parse_arguments()
summaries = {}
for n_ranks in (1, 2):
    directory = f"shell_triangles_np{n_ranks}"
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, OPTIONS + ["-output_dir", directory], timeout=120)
    with open(os.path.join(directory, "summary.json")) as summary:
        summaries[n_ranks] = json.load(summary)

serial, parallel = (summaries[n]["figures"]["structure"]["point_displacements"] for n in (1, 2))
print("1 rank:", serial, "\n2 ranks:", parallel)
failures = []
if sorted(serial) != sorted(parallel) or "monitor" not in serial:
    failures.append(f"point sets differ: {sorted(serial)} vs {sorted(parallel)}")
elif abs(serial["monitor"][2]) < 1e-3:
    failures.append(f"the plate barely moved: {serial['monitor']}")
else:
    for name, one in serial.items():
        scale = max(abs(value) for value in one)
        for axis, (a, b) in enumerate(zip(one, parallel[name])):
            if abs(a - b) > TOLERANCE * scale:
                failures.append(f"{name}[{axis}]: 1 rank {a!r}, 2 ranks {b!r}")
for key in ("steps", "cells"):
    one, two = (summaries[n]["figures"]["structure"][key] for n in (1, 2))
    if one != two:
        failures.append(f"{key}: 1 rank {one}, 2 ranks {two}")
print("\n".join(failures) if failures else "2-rank triangle run matches the 1-rank run")
sys.exit(1 if failures else 0)
