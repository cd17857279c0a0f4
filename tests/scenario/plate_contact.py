#!/usr/bin/env python3
"""A contact charge against a clamped plate (-scene plate_charge, the case's setting at 8 mm
particles for 0.1 ms): 50 g of TNT touching a 3 mm steel plate in water, quarter model.

1. With erosion off (-fem_erosion_fraction 0) the intact plate holds the products at GPa: no
   fluid particle behind the wall at any step (leaked_particles 0) and the coupled energy changes
   by less than 1%.
2. With erosion the plate opens: cells erode, their interface particles go, the hole's radius and
   the damage stage are reported.
3. 1 and 2 ranks (the plate's cells and the fluid partitioned differently) give the same
   structure history to 1e-10, erosion included.
"""
import json
import os
import shutil
import sys

import numpy as np

from _scenario_common import parse_arguments, run_undex

args = parse_arguments()
case = os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml")
small = ["-options_file", case, "-sph_dx", "0.008", "-sph_sponge_width", "0.04",
         "-shell_plate_cells", "24,24", "-end_time", "1e-4", "-output_interval", "5e-5"]


def run(name, options, n_ranks=1):
    directory = os.path.abspath(name)
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, small + options + ["-output_dir", directory])
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)
    history = np.genfromtxt(os.path.join(directory, "structure.csv"), delimiter=",", names=True)
    return summary, history


ok = True
# 1.
summary, _ = run("plate_contact_intact", ["-fem_erosion_fraction", "0"])
structure = summary["figures"]["structure"]
energy = summary["budgets"]["coupled"]["largest_energy_change_relative"]
print(f"intact: {structure['leaked_particles']} particles behind the wall, energy {energy:.1e}, "
      f"centre deflection {structure['centre_deflection_peak']:.4f} m, stage "
      f"{structure['damage_stage']}")
ok &= structure["leaked_particles"] == 0 and energy < 1e-2
ok &= structure["eroded_cells"] == 0 and structure["damage_stage"] == "bulging"

# 2. and 3.
one_summary, one = run("plate_contact_np1", [])
two_summary, two = run("plate_contact_np2", [], n_ranks=2)
structure = one_summary["figures"]["structure"]
print(f"eroding: {structure['eroded_cells']} cells eroded, "
      f"{structure['interface_particles_removed']} interface particles removed, hole radius "
      f"{structure['hole_radius']:.4f} m, {structure['petals']} petals ({structure['damage_stage']}),"
      f" cells per rank on 2 ranks {two_summary['figures']['structure']['cells_per_rank']}, "
      f"interface particles per rank {two_summary['figures']['structure']['interface_particles_per_rank']}")
ok &= structure["eroded_cells"] > 0 and structure["interface_particles_removed"] > 0
ok &= structure["hole_radius"] > 0 and structure["damage_stage"] in ("discing", "petalling")
for column in ("mean_velocity_z", "force_z", "monitor_uz", "energy"):
    scale = max(np.max(np.abs(one[column])), 1e-300)
    difference = np.max(np.abs(one[column] - two[column])) / scale
    print(f"1 vs 2 ranks, {column}: {difference:.1e}")
    ok &= len(one) == len(two) and difference < 1e-10
ok &= one_summary["figures"]["structure"]["eroded_cells"] == \
    two_summary["figures"]["structure"]["eroded_cells"]
sys.exit(0 if ok else 1)
