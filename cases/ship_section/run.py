#!/usr/bin/env python3
"""Runs cases/ship_section (SPH-FEM, the committed 10 mm mesh) at each particle spacing on each
rank count, every rank under /usr/bin/time -v, and prints the size table of
docs/cases/ship_section.md: particles, elements, steps, wall time, the ranks' summed peak memory,
the 1 -> N rank speed-up and parallel efficiency; then the damage figures and the pictures of
cases/stiffened_plate/plot.py for the finest level on the most ranks.

    /usr/bin/python3 cases/ship_section/run.py [--levels 10,6] [--ranks 1,2] [--undex build/undex]
                                               [--end-time 3e-4]

Each run writes out/ship_section_<dx>mm_np<N>/; the table goes to out/ship_section_sizes.json."""
import argparse
import glob
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def peak_memory_mb(directory):
    """The ranks' peak resident sets summed, from their /usr/bin/time -v reports [MB]."""
    total = 0.0
    for path in glob.glob(os.path.join(directory, "time_rank*.txt")):
        with open(path) as handle:
            match = re.search(r"Maximum resident set size \(kbytes\): (\d+)", handle.read())
        total += int(match.group(1)) / 1024.0
    return total


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--levels", default="10,6", help="particle spacings in mm")
    parser.add_argument("--ranks", default="1,2", help="rank counts")
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--end-time", default="3e-4")
    args = parser.parse_args()
    rows = []
    for level in [float(value) for value in args.levels.split(",")]:
        dx = 1e-3 * level
        for ranks in [int(value) for value in args.ranks.split(",")]:
            out = os.path.join(ROOT, "out", f"ship_section_{level:g}mm_np{ranks}")
            os.makedirs(out, exist_ok=True)
            for old in glob.glob(os.path.join(out, "time_rank*.txt")):
                os.remove(old)
            undex = " ".join([args.undex, "-options_file",
                              os.path.join(HERE, "case.yaml"), "-sph_dx", str(dx),
                              "-sph_sponge_width", str(5 * dx), "-end_time", args.end_time,
                              "-output_dir", out, "-progress_interval", "1000"])
            rank_report = os.path.join(out, "time_rank${OMPI_COMM_WORLD_RANK}.txt")
            subprocess.run(["mpiexec", "-n", str(ranks), "--oversubscribe", "sh", "-c",
                            f"/usr/bin/time -v -o {rank_report} {undex}"], check=True, cwd=ROOT)
            with open(os.path.join(out, "summary.json")) as handle:
                summary = json.load(handle)
            structure = summary["figures"]["structure"]
            rows.append({
                "dx_mm": level, "ranks": ranks, "particles": summary["particles"]["initial"],
                "elements": structure["cells"],
                "interface_particles": structure["interface_particles"],
                "steps": summary["steps"], "wall_s": summary["wall_time_s"],
                "memory_mb": peak_memory_mb(out),
                "keel_deflection_peak": structure["centre_deflection_peak"],
                "hole_radius": structure["hole_radius"], "petals": structure["petals"],
                "damage_stage": structure["damage_stage"],
                "bottom_cells_eroded": structure["eroded_cells"] - structure["dry_cells_eroded"],
                "dry_cells_eroded": structure["dry_cells_eroded"],
                "max_plastic_strain": structure.get("max_plastic_strain"),
                "leaked_particles": structure["leaked_particles"],
                "energy_change": summary["budgets"]["coupled"]["largest_energy_change_relative"],
                "directory": out})
    print(f"{'dx':>4s} {'ranks':>5s} {'particles':>9s} {'elements':>8s} {'steps':>6s} "
          f"{'wall':>7s} {'memory':>8s} {'speed-up':>8s} {'eff.':>5s} {'keel':>8s} {'hole R':>7s} "
          f"{'dry':>4s} {'dE':>8s}")
    for row in rows:
        one = next(r for r in rows if r["dx_mm"] == row["dx_mm"] and r["ranks"] == 1)
        speed_up = one["wall_s"] / row["wall_s"]
        row["speed_up"], row["efficiency"] = speed_up, speed_up / row["ranks"]
        print(f"{row['dx_mm']:4g} {row['ranks']:5d} {row['particles']:9d} {row['elements']:8d} "
              f"{row['steps']:6d} {row['wall_s']:6.1f}s {row['memory_mb']:6.0f}MB "
              f"{speed_up:8.2f} {row['efficiency']:5.2f} "
              f"{1e3 * row['keel_deflection_peak']:6.2f}mm {1e3 * row['hole_radius']:5.1f}mm "
              f"{row['dry_cells_eroded']:4d} {row['energy_change']:8.1e}")
    with open(os.path.join(ROOT, "out", "ship_section_sizes.json"), "w") as handle:
        json.dump(rows, handle, indent=1)
    subprocess.run([sys.executable, os.path.join(ROOT, "cases", "stiffened_plate", "plot.py"),
                    rows[-1]["directory"], "--wetted-z", "0.002", "--cut-z", "0.2",
                    "--elevation", "-25"], check=True)


if __name__ == "__main__":
    main()
