#!/usr/bin/env python3
"""The midship section of cases/ship_section at the scenario size: its Gmsh geometry meshed here
at 20 mm, 10 mm particles, 0.1 ms, the FEM shell, the water under the flat bottom only (the
wetted part; bilge, side, deck and the double bottom are dry).

1. Only the bottom carries the glue: the wetted area is the flat bottom's (0.3 m x 0.3 m), the
   interface particles are the bottom cells' alone, and no fluid particle crosses the bottom.
2. The coupled energy closes within 1%.
3. The keel under the charge deflects upwards and yields, and the double bottom (the centre
   girder over the charge) carries load: the section deflects less at the keel than a bare plate
   of the same flat bottom, clamped on its edges, in the same water (below 0.7; measured 0.43).
4. 1 and 2 ranks (the section's cells and the fluid partitioned differently) give the same
   structure history to 1e-10.
"""
import os
import subprocess
import sys

import numpy as np

from _scenario_common import parse_arguments, run_case

args = parse_arguments()
case_dir = os.path.join(args.source_dir, "cases", "ship_section")
small = ["-sph_dx", "0.01", "-sph_sponge_width", "0.04", "-end_time", "1e-4",
         "-output_interval", "5e-5", "-progress_interval", "1000"]
mesh = os.path.abspath("ship_section_20mm.msh")
subprocess.run(["gmsh", "-2", "-format", "msh22", "-setnumber", "cell", "0.02",
                os.path.join(case_dir, "ship_section.geo"), "-o", mesh],
               check=True, capture_output=True)


def run(name, options, n_ranks=1):
    summary, history = run_case(args, name, options + small, n_ranks)
    return summary["figures"]["structure"], summary["budgets"]["coupled"], history


section = ["-options_file", os.path.join(case_dir, "case.yaml"), "-shell_mesh", mesh]
one, coupled, history_one = run("ship_section_np1", section)
two, _, history_two = run("ship_section_np2", section, n_ranks=2)
# The bare bottom: the built-in plate over the same box (4 mm, clamped on its far edges)
# (the section's bottom cells: 15 along x, 16 across; the same interface particles)
bare, _, _ = run("ship_section_bare",
                 ["-options_file", os.path.join(args.source_dir, "cases", "plate_contact",
                                                "case.yaml"),
                  "-water_box", "0,0.3,0,0.3,-0.15,0", "-shell_part_plate_thickness", "0.004",
                  "-shell_plate_cells", "15,16"])
ok = True
print(f"section: {one['cells']} cells, {one['interface_particles']} interface particles, wetted "
      f"area {one['wetted_area']:.6g} m^2, keel deflection {one['centre_deflection_peak']:.4e} m "
      f"(bare bottom {bare['centre_deflection_peak']:.4e} m), max plastic strain "
      f"{one['max_plastic_strain']:.3f}, leaked {one['leaked_particles']}, energy change "
      f"{coupled['largest_energy_change_relative']:.2e}")
ok &= abs(one["wetted_area"] - 0.09) < 1e-12 and one["leaked_particles"] == 0
ok &= one["interface_particles"] == bare["interface_particles"]
ok &= coupled["largest_energy_change_relative"] < 0.01
ok &= one["centre_deflection_peak"] > 0.0 and one["max_plastic_strain"] > 0.0
ratio = one["centre_deflection_peak"] / bare["centre_deflection_peak"]
print(f"keel deflection over the bare bottom's: {ratio:.3f}")
ok &= ratio < 0.7
for column in ("mean_velocity_z", "force_z", "monitor_uz", "momentum_z"):
    scale = max(np.max(np.abs(history_one[column])), 1e-300)
    difference = np.max(np.abs(history_one[column] - history_two[column])) / scale
    print(f"1 vs 2 ranks, {column}: {difference:.1e}")
    ok &= len(history_one) == len(history_two) and difference < 1e-10
print(f"cells per rank on 2 ranks {two['cells_per_rank']}, interface particles per rank "
      f"{two['interface_particles_per_rank']}")
sys.exit(0 if ok else 1)
