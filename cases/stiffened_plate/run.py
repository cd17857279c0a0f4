#!/usr/bin/env python3
"""Runs cases/stiffened_plate: the charge at mid-panel (case.yaml), the charge under a stiffener
(under_stiffener.yaml) and the bare plate of cases/plate_contact on the same 5 mm cells, all at
the case's 6 mm particles to 0.4 ms, and prints the table of docs/cases/stiffened_plate.md
(deflection, hole, damage, cost); then the pictures of plot.py.

    /usr/bin/python3 cases/stiffened_plate/run.py [--ranks 2] [--undex build/undex]
                                                  [--structure fem|sph] [--end-time 4e-4]
                                                  [--runs bare,mid_panel,under_stiffener]

--structure sph runs the three full SPH (the SPH shell, its particles at the meshes' vertices).
Each run writes out/stiffened_plate_<name>[_sph]/; the table goes to
out/stiffened_plate[_sph].json as well."""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RUNS = (("bare", os.path.join(ROOT, "cases", "plate_contact", "case.yaml")),
        ("mid_panel", os.path.join(HERE, "case.yaml")),
        ("under_stiffener", os.path.join(HERE, "under_stiffener.yaml")))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--structure", choices=("fem", "sph"), default="fem")
    parser.add_argument("--end-time", default="4e-4")
    parser.add_argument("--runs", default="bare,mid_panel,under_stiffener",
                        help="which of bare, mid_panel, under_stiffener")
    args = parser.parse_args()
    chosen = args.runs.split(",")
    tag = "" if args.structure == "fem" else "_sph"
    rows, directories = [], []
    for name, options_file in [run for run in RUNS if run[0] in chosen]:
        out = os.path.join(ROOT, "out", f"stiffened_plate_{name}{tag}")
        command = ["mpiexec", "-n", str(args.ranks), "--oversubscribe", args.undex,
                   "-options_file", options_file, "-cpl_structure", args.structure,
                   "-end_time", args.end_time, "-output_dir", out, "-progress_interval", "1000"]
        if name == "bare":
            command += ["-shell_plate_cells", "40,40"]  # the meshes' 5 mm plate cells
        start = time.time()
        subprocess.run(command, check=True, cwd=ROOT)
        wall = time.time() - start
        with open(os.path.join(out, "summary.json")) as handle:
            summary = json.load(handle)
        structure = summary["figures"]["structure"]
        coupled = summary["budgets"]["coupled"]
        rows.append({"run": name, "cells": structure["cells"],
                     "interface_particles": structure["interface_particles"],
                     "centre_deflection_peak": structure["centre_deflection_peak"],
                     "largest_intact_deflection_final": structure["largest_intact_deflection_final"],
                     "hole_radius": structure["hole_radius"], "petals": structure["petals"],
                     "damage_stage": structure["damage_stage"],
                     "max_plastic_strain": structure.get("max_plastic_strain"),
                     "dry_eroded": structure.get("dry_cells_eroded",
                                                 structure.get("dry_failed_particles")),
                     "leaked_particles": structure["leaked_particles"],
                     "energy_change": coupled["largest_energy_change_relative"],
                     "steps": summary.get("steps"), "wall_s": wall})
        directories.append(out)
    print(f"{'run':16s} {'cells':>6s} {'centre':>9s} {'intact':>9s} {'hole R':>8s} "
          f"{'petals':>6s} {'stage':>10s} {'dry':>4s} {'leak':>4s} {'dE':>8s} {'wall':>7s}")
    for row in rows:
        print(f"{row['run']:16s} {row['cells']:6d} {1e3 * row['centre_deflection_peak']:7.2f}mm "
              f"{1e3 * row['largest_intact_deflection_final']:7.2f}mm "
              f"{1e3 * row['hole_radius']:6.1f}mm {row['petals']:6d} {row['damage_stage']:>10s} "
              f"{row['dry_eroded']:4d} {row['leaked_particles']:4d} {row['energy_change']:8.1e} "
              f"{row['wall_s']:6.0f}s")
    with open(os.path.join(ROOT, "out", f"stiffened_plate{tag}.json"), "w") as handle:
        json.dump(rows, handle, indent=1)
    subprocess.run([sys.executable, os.path.join(HERE, "plot.py")] + directories, check=True)


if __name__ == "__main__":
    main()
