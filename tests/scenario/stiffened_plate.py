#!/usr/bin/env python3
"""The stiffened plate of cases/stiffened_plate at the scenario size: its Gmsh geometry meshed
here at 10 mm (20 x 20 plate cells in the quarter, 4 across each stiffener's height), 8 mm
particles, 0.1 ms, the FEM shell, only the plate wetted (-cpl_wetted_parts plate); against the
bare plate of cases/plate_contact on the same 20 x 20 cells.

1. Only the wetted part carries the glue: the stiffened plates have exactly the bare plate's
   interface particles and wetted area (0.04 m^2), and no fluid particle crosses the plate.
2. The coupled energy closes within 1% and a hole opens at the charge in every run.
3. Stiffeners 0.1 m from the charge leave the centre's early response alone: the mid-panel
   charge's centre deflection is the bare plate's to 1% (measured 5e-6).
4. A stiffener over the charge holds the plate: the centre deflects less than 0.6 times the bare
   plate's (measured 0.40).
"""
import os
import subprocess
import sys

from _scenario_common import parse_arguments, run_case

args = parse_arguments()
case_dir = os.path.join(args.source_dir, "cases", "stiffened_plate")
small = ["-sph_dx", "0.008", "-sph_sponge_width", "0.04", "-end_time", "1e-4",
         "-output_interval", "5e-5", "-progress_interval", "1000"]


def mesh(name, under_stiffener):
    path = os.path.abspath(name + ".msh")
    subprocess.run(["gmsh", "-2", "-format", "msh22", "-setnumber", "under_stiffener",
                    str(under_stiffener), "-setnumber", "cell", "0.01",
                    os.path.join(case_dir, "stiffened_plate.geo"), "-o", path],
                   check=True, capture_output=True)
    return path


def run(name, options):
    summary, _ = run_case(args, name, options + small)
    return summary["figures"]["structure"], summary["budgets"]["coupled"]


bare = run("stiffened_bare", ["-options_file",
                              os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml"),
                              "-shell_plate_cells", "20,20"])
mid = run("stiffened_mid_panel", ["-options_file", os.path.join(case_dir, "case.yaml"),
                                  "-shell_mesh", mesh("stiffened_mid_panel", 0)])
under = run("stiffened_under", ["-options_file", os.path.join(case_dir, "under_stiffener.yaml"),
                                "-shell_mesh", mesh("stiffened_under", 1)])
ok = True
for name, (structure, coupled) in (("bare", bare), ("mid_panel", mid), ("under", under)):
    print(f"{name}: {structure['cells']} cells, {structure['interface_particles']} interface "
          f"particles, wetted area {structure['wetted_area']:.6g} m^2, centre deflection "
          f"{structure['centre_deflection_peak']:.5e} m, hole radius {structure['hole_radius']:.4e}"
          f" m, leaked {structure['leaked_particles']}, energy change "
          f"{coupled['largest_energy_change_relative']:.2e}")
    ok &= structure["interface_particles"] == bare[0]["interface_particles"]
    ok &= abs(structure["wetted_area"] - 0.04) < 1e-12 and structure["leaked_particles"] == 0
    ok &= coupled["largest_energy_change_relative"] < 0.01 and structure["hole_radius"] > 0.0
ok &= mid[0]["cells"] > bare[0]["cells"] and under[0]["cells"] > bare[0]["cells"]
centre = lambda run: run[0]["centre_deflection_peak"]
print(f"centre deflection over the bare plate's: mid-panel {centre(mid) / centre(bare):.6f}, "
      f"under a stiffener {centre(under) / centre(bare):.3f}")
ok &= abs(centre(mid) / centre(bare) - 1.0) < 0.01
ok &= centre(under) < 0.6 * centre(bare)
sys.exit(0 if ok else 1)
