#!/usr/bin/env python3
"""Runs cases/plate_contact at several particle spacings (default 6, 4 and 3 mm; the plate's cells
follow, 5, 3.33 and 2.5 mm) and prints the table of docs/cases/plate_contact.md: hole radius,
petals, damage stage, deflection, cost; with Keil's and Rajendran-Narasimhan's hole radii.

    /usr/bin/python3 cases/plate_contact/run.py [--levels 6,4,3] [--ranks 2] [--undex build/undex]
                                                [--structure fem|sph]

--structure sph runs the case full SPH (the SPH shell, its particles at the same mesh's vertices).
Each level writes out/plate_contact_<dx>mm/ (out/plate_contact_sph_<dx>mm/ with sph: the case's
output contract) and the pictures of plot.py; the table goes to out/plate_contact_levels.json
(out/plate_contact_sph_levels.json) as well."""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# The case's charge and plate (case.yaml) and the steel's figures (src/materials, built-in steel).
CHARGE_MASS = 0.05       # kg of TNT
THICKNESS = 0.003        # m
YIELD_STRESS = 235e6     # Pa, static
FAILURE_STRAIN = 0.26    # the built-in steel's eps_f
TNT_ENERGY = 4.184e6     # J/kg (the TNT equivalent's definition)


def keil_radius(mass, thickness):
    """Keil's contact-explosion hole radius R = 0.0704 sqrt(W / d), read here with W in kg and d
    in m, R in m (the SI reading of the formula as it is usually quoted)."""
    return 0.0704 * math.sqrt(mass / thickness)


def rajendran_narasimhan_radius(mass, thickness, beta):
    """R = sqrt(2 beta W E_TNT / (pi d sigma_s eps_f)) (Rajendran & Narasimhan 2001), with beta
    the fraction of the explosive's energy that does the plate's membrane work."""
    return math.sqrt(2.0 * beta * mass * TNT_ENERGY /
                     (math.pi * thickness * YIELD_STRESS * FAILURE_STRAIN))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--levels", default="6,4,3", help="particle spacings in mm")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--structure", choices=("fem", "sph"), default="fem",
                        help="the plate as the FEM shell (SPH-FEM) or the SPH shell (full SPH)")
    args = parser.parse_args()
    tag = "" if args.structure == "fem" else "sph_"
    rows = []
    for level in [float(value) for value in args.levels.split(",")]:
        dx = 1e-3 * level
        cells = int(round(0.2 / (0.8333 * dx)))  # cells about 5/6 of the spacing
        out = os.path.join(ROOT, "out", f"plate_contact_{tag}{level:g}mm")
        command = ["mpiexec", "-n", str(args.ranks), "--oversubscribe", args.undex,
                   "-options_file", os.path.join(HERE, "case.yaml"), "-sph_dx", str(dx),
                   "-sph_sponge_width", str(5 * dx), "-shell_plate_cells", f"{cells},{cells}",
                   "-cpl_structure", args.structure, "-output_dir", out,
                   "-progress_interval", "30"]
        print(" ".join(command), flush=True)
        subprocess.run(command, check=True)
        subprocess.run([sys.executable, os.path.join(HERE, "plot.py"), out], check=True)
        with open(os.path.join(out, "summary.json")) as handle:
            summary = json.load(handle)
        structure = summary["figures"]["structure"]
        rows.append({"dx_mm": level, "cells": cells * cells, "particles": summary["particles"]["initial"],
                     "steps": summary["steps"], "wall_time_s": summary["wall_time_s"],
                     "ranks": args.ranks, "hole_radius": structure["hole_radius"],
                     "petals": structure["petals"], "stage": structure["damage_stage"],
                     "first_erosion_time": structure["first_erosion_time"],
                     "centre_deflection_peak": structure["centre_deflection_peak"],
                     "largest_intact_deflection_final": structure["largest_intact_deflection_final"],
                     "eroded_cells": structure.get("eroded_cells",
                                                   structure.get("failed_particles")),
                     "leaked_particles": structure["leaked_particles"],
                     "energy_change": summary["budgets"]["coupled"]["largest_energy_change_relative"]})
    keil = keil_radius(CHARGE_MASS, THICKNESS)
    print(f"\nKeil: R = {keil:.3f} m; Rajendran-Narasimhan: R = "
          f"{rajendran_narasimhan_radius(CHARGE_MASS, THICKNESS, 1.0):.3f} sqrt(beta) m")
    print("| dx [mm] | cells | particles | steps | wall [s] | hole R [m] | beta for R-N | petals | "
          "stage | first erosion [ms] | centre defl. before [mm] | largest defl. [mm] | "
          "energy |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        beta = (row["hole_radius"] / rajendran_narasimhan_radius(CHARGE_MASS, THICKNESS, 1.0)) ** 2
        first = row["first_erosion_time"]
        print(f"| {row['dx_mm']:g} | {row['cells']} | {row['particles']} | {row['steps']} | "
              f"{row['wall_time_s']:.0f} | {row['hole_radius']:.4f} | {beta:.4f} | {row['petals']} | "
              f"{row['stage']} | {1e3 * first if first else float('nan'):.3f} | "
              f"{1e3 * row['centre_deflection_peak']:.1f} | "
              f"{1e3 * row['largest_intact_deflection_final']:.1f} | {row['energy_change']:.1e} |")
    os.makedirs(os.path.join(ROOT, "out"), exist_ok=True)
    with open(os.path.join(ROOT, "out", f"plate_contact_{tag}levels.json"), "w") as handle:
        json.dump({"keil_radius": keil, "levels": rows}, handle, indent=1)


if __name__ == "__main__":
    main()
