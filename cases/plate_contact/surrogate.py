#!/usr/bin/env python3
"""The pressure-load surrogate of cases/plate_contact: the same quarter plate (0.4 m x 0.4 m x 3 mm
built-in steel, symmetry on x = 0 and y = 0, clamped on the other two edges, 50 g of TNT touching
its centre) run by the FEM shell alone (-scene shell) under the charge's free-field load law
(-shell_pressure_profile charge, docs/theory/shell.md "Charge load") at the coupled run's three
meshes, for each footprint treatment (-shell_charge_footprint cap|detonation) with and without the
water's radiation term (-shell_pressure_impedance: rho c of the built-in water, or 0). Writes the
plate rows of docs/speed-accuracy.md: hole radius, eroded cells, petals, the first erosion, the
centre's deflection before it and at 30 us, wall time and peak memory (/usr/bin/time -v), with
the errors against the finest coupled (SPH-FEM) run as docs/cases/plate_contact.md records it
(the coupled runs are not rerun).

    /usr/bin/python3 cases/plate_contact/surrogate.py [--levels 40,60,80] [--undex build/undex]
        [--out out/plate_surrogate] [--footprints cap,detonation] [--impedances water,0]
        [--coupled 6] [--quick]

--coupled 6 also runs the coupled case at 6 mm on one rank for its wall time and memory on the same
machine (about a minute); --quick runs one 20 x 20 level to 0.1 ms (the scenario test). The table
goes to OUT/surrogate.json and to the terminal; each run's directory OUT/<footprint>_z<Z>/cells<N>
keeps its summary.json, fields and log.txt."""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

CHARGE_MASS = 0.05   # kg of TNT (case.yaml)
THICKNESS = 0.003    # m
HALF_SIDE = 0.2      # m, the quarter plate's side
WATER_IMPEDANCE = 1000.0 * math.sqrt(2.19e9 / 1000.0)  # rho0 c0 of the built-in water [Pa s/m]
END_TIME = 4e-4

# The coupled SPH-FEM runs of docs/cases/plate_contact.md ("Figures", 2 ranks, 2026-12-22): particle
# spacing [mm], shell cells per quarter side, wall time [s], hole radius [m], eroded cells,
# petals, first erosion [s], centre deflection before it [m]. The 3 mm level is the reference.
COUPLED = [
    {"dx_mm": 6, "cells": 40, "wall_time_s": 30.0, "hole_radius": 0.0374, "eroded_cells": 44,
     "petals": 4, "first_erosion_time": 26e-6, "centre_deflection": 0.0198},
    {"dx_mm": 4, "cells": 60, "wall_time_s": 295.0, "hole_radius": 0.0308, "eroded_cells": 67,
     "petals": 4, "first_erosion_time": 29e-6, "centre_deflection": 0.0205},
    {"dx_mm": 3, "cells": 80, "wall_time_s": 669.0, "hole_radius": 0.0296, "eroded_cells": 110,
     "petals": 4, "first_erosion_time": 30e-6, "centre_deflection": 0.0208},
]
REFERENCE = COUPLED[-1]


def charge_radius(mass):
    """r0 of a TNT sphere of the built-in tnt's density, 1630 kg/m^3."""
    return (3.0 * mass / (4.0 * math.pi * 1630.0)) ** (1.0 / 3.0)


def timed_run(command, log_path):
    """Runs command under /usr/bin/time -v; returns (wall seconds, peak RSS in MiB)."""
    start = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.run(["/usr/bin/time", "-v"] + command, stdout=log,
                              stderr=subprocess.STDOUT)
    wall = time.monotonic() - start
    with open(log_path) as log:
        text = log.read()
    if proc.returncode != 0:
        sys.exit(f"surrogate: {' '.join(command)} failed ({proc.returncode}); see {log_path}")
    match = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    return wall, (int(match.group(1)) / 1024.0 if match else float("nan"))


def cracks_on_circle(eroded, n_cells, radius):
    """The cracks of the whole plate crossing the circle of `radius` about the charge's axis, from
    the quarter's eroded flags (eroded[i][j], cell i along x): fem/hole_figures.cpp's rule (720
    samples a turn, a run on a mirror line counted once per image of the line)."""
    arc = 0.5 * math.pi
    samples = 181
    states = []
    for k in range(samples):
        angle = min(max(arc * k / 180, 1e-9), arc - 1e-9)
        x, y = radius * math.cos(angle), radius * math.sin(angle)
        i, j = int(x / HALF_SIDE * n_cells), int(y / HALF_SIDE * n_cells)
        if i >= n_cells or j >= n_cells:
            return -1
        states.append(1 if eroded[i][j] else 0)
    if sum(states) == samples:
        return -1
    cracks = 0
    for k in range(samples):
        if states[k] != 1 or (k > 0 and states[k - 1] == 1):
            continue
        end = k
        while end + 1 < samples and states[end + 1] == 1:
            end += 1
        cracks += 2 if (k == 0 or end == samples - 1) else 4
    return cracks


def eroded_grid(fields_path, n_cells):
    """eroded[i][j] of the quarter's cells (i along x) at the last frame of fields.h5, each cell
    placed by its reference centroid (the first frame's corners)."""
    with h5py.File(fields_path, "r") as fields:
        frames = sorted(name for name in fields["shell"] if name.startswith("frame_"))
        corners = fields["shell"][frames[0]]["coordinates"][:]
        topology = fields["shell"][frames[0]]["topology"][:]
        flags = fields["shell"][frames[-1]]["eroded"][:]
    centroids = corners[topology].mean(axis=1)
    eroded = [[False] * n_cells for _ in range(n_cells)]
    for centroid, flag in zip(centroids, flags):
        if flag > 0.5:
            i, j = (int(centroid[axis] / HALF_SIDE * n_cells) for axis in (0, 1))
            eroded[i][j] = True
    return eroded


def petal_count(eroded, n_cells, hole_radius):
    if hole_radius <= 0.0:
        return 0
    most = max(cracks_on_circle(eroded, n_cells, factor * hole_radius)
               for factor in (1.25, 1.5, 2.0))
    return most if most >= 2 else 0


def shell_command(undex, cells, out, end_time, impedance, extra):
    r0 = charge_radius(CHARGE_MASS)
    return [undex, "-scene", "shell", "-shell_plate_size", f"{HALF_SIDE},{HALF_SIDE}",
            "-shell_plate_cells", f"{cells},{cells}", "-shell_part_plate_thickness", str(THICKNESS),
            "-shell_part_plate_material", "steel", "-shell_bc_edge_xmin", "symmetry",
            "-shell_bc_edge_ymin", "symmetry", "-shell_bc_edge_xmax", "clamped",
            "-shell_bc_edge_ymax", "clamped", "-shell_monitor_point", "0,0,0",
            "-shell_pressure_profile", "charge", "-shell_charge_mass", str(CHARGE_MASS),
            # (touching the plate's wetted face, half the thickness below its mid-surface)
            "-shell_charge_centre", f"0,0,{-(r0 + 0.5 * THICKNESS):.6e}",
            "-shell_pressure_impedance", f"{impedance:.6g}", "-end_time", f"{end_time:.6g}",
            "-output_interval", "2e-5", "-output_dir", out] + extra


def short_run(undex, cells, out, end_time, impedance, extra):
    """The same run stopped at end_time (its steps are the same up to there): the centre's peak
    and final deflection."""
    os.makedirs(out, exist_ok=True)
    subprocess.run(shell_command(undex, cells, out, end_time, impedance, extra), check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as handle:
        structure = json.load(handle)["figures"]["structure"]
    return structure["centre_deflection_peak"], structure["centre_deflection_final"]


def run_level(undex, cells, out_root, end_time, footprint, impedance):
    extra = ["-shell_charge_footprint", footprint]
    out = os.path.join(out_root, f"cells{cells}")
    os.makedirs(out, exist_ok=True)
    command = shell_command(undex, cells, out, end_time, impedance, extra)
    print(" ".join(command), flush=True)
    wall, memory = timed_run(command, os.path.join(out, "log.txt"))
    with open(os.path.join(out, "summary.json")) as handle:
        summary = json.load(handle)
    structure = summary["figures"]["structure"]
    times = [record["time"] for record in structure["eroded"]]
    eroded = eroded_grid(os.path.join(out, "fields.h5"), cells)
    n_eroded = len(times)
    cell_area = (HALF_SIDE / cells) ** 2
    hole_radius = math.sqrt(4.0 * n_eroded * cell_area / math.pi)  # the whole plate's hole
    # The centre's deflection before the first erosion (as the coupled runs report it; the whole
    # run's peak where nothing erodes) and at 30 us, about when the coupled runs' first cell erodes.
    deflection = structure["centre_deflection_peak"]
    first = min(times) if times else None
    if first is not None:
        deflection = short_run(undex, cells, os.path.join(out, "to_first_erosion"), first,
                               impedance, extra)[0]
    at_30us = short_run(undex, cells, os.path.join(out, "to_30us"), min(end_time, 3e-5),
                        impedance, extra)[1]
    return {"method": f"load-law FEM ({footprint}, Z = {impedance:.3g})", "footprint": footprint,
            "impedance": impedance, "cells": cells, "element_mm": 1e3 * HALF_SIDE / cells,
            "steps": summary["steps"], "wall_time_s": wall,
            "solver_wall_time_s": summary.get("wall_time_s"), "peak_rss_mib": memory,
            "hole_radius": hole_radius, "eroded_cells": n_eroded,
            "petals": petal_count(eroded, cells, hole_radius),
            "first_erosion_time": first, "centre_deflection": deflection,
            "centre_deflection_30us": at_30us,
            "hole_error": hole_radius / REFERENCE["hole_radius"] - 1.0,
            "deflection_error": deflection / REFERENCE["centre_deflection"] - 1.0,
            "command": " ".join(command)}


def run_coupled(undex, level_mm, out_root):
    """The coupled case at one level on one rank, for its wall time and memory here."""
    dx = 1e-3 * level_mm
    cells = int(round(0.2 / (0.8333 * dx)))
    out = os.path.join(out_root, f"coupled_{level_mm:g}mm")
    os.makedirs(out, exist_ok=True)
    command = [undex, "-options_file", os.path.join(HERE, "case.yaml"), "-sph_dx", str(dx),
               "-sph_sponge_width", str(5 * dx), "-shell_plate_cells", f"{cells},{cells}",
               "-output_dir", out, "-progress_interval", "30"]
    print(" ".join(command), flush=True)
    wall, memory = timed_run(command, os.path.join(out, "log.txt"))
    with open(os.path.join(out, "summary.json")) as handle:
        summary = json.load(handle)
    structure = summary["figures"]["structure"]
    return {"method": "SPH-FEM (1 rank, rerun here)", "dx_mm": level_mm, "cells": cells,
            "first_erosion_time": structure["first_erosion_time"],
            "steps": summary["steps"], "wall_time_s": wall, "peak_rss_mib": memory,
            "hole_radius": structure["hole_radius"], "eroded_cells": structure["eroded_cells"],
            "petals": structure["petals"], "centre_deflection": structure["centre_deflection_peak"],
            "hole_error": structure["hole_radius"] / REFERENCE["hole_radius"] - 1.0,
            "deflection_error":
                structure["centre_deflection_peak"] / REFERENCE["centre_deflection"] - 1.0,
            "command": " ".join(command)}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--levels", default="40,60,80", help="shell cells per quarter side")
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "plate_surrogate"))
    parser.add_argument("--footprints", default="cap,detonation",
                        help="-shell_charge_footprint values to run")
    parser.add_argument("--impedances", default="water,0",
                        help="-shell_pressure_impedance values [Pa s/m] to run (water: rho c of "
                             "the built-in water; 0: no radiation term)")
    parser.add_argument("--coupled", default="", help="coupled levels [mm] to rerun on 1 rank")
    parser.add_argument("--quick", action="store_true", help="one 20 x 20 level to 0.1 ms")
    args = parser.parse_args()
    levels = [20] if args.quick else [int(value) for value in args.levels.split(",")]
    end_time = 1e-4 if args.quick else END_TIME
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for footprint in args.footprints.split(","):
        for value in args.impedances.split(","):
            impedance = WATER_IMPEDANCE if value == "water" else float(value)
            variant = os.path.join(args.out, f"{footprint}_z{impedance:.3g}")
            rows += [run_level(args.undex, cells, variant, end_time, footprint, impedance)
                     for cells in levels]
    coupled = [run_coupled(args.undex, float(level), args.out)
               for level in args.coupled.split(",") if level]
    for row in COUPLED:
        row.update({"method": "SPH-FEM (recorded)",
                    "hole_error": row["hole_radius"] / REFERENCE["hole_radius"] - 1.0,
                    "deflection_error":
                        row["centre_deflection"] / REFERENCE["centre_deflection"] - 1.0})
    result = {"end_time": end_time, "water_impedance": WATER_IMPEDANCE, "surrogate": rows,
              "coupled_rerun": coupled, "coupled_recorded": COUPLED,
              "reference": "SPH-FEM 3 mm (docs/cases/plate_contact.md)",
              "full_sph": "not yet available"}
    with open(os.path.join(args.out, "surrogate.json"), "w") as handle:
        json.dump(result, handle, indent=1)

    def memory(row):
        value = row.get("peak_rss_mib")
        return "not recorded" if value is None else f"{value:.0f} MiB"

    print("\n| method | resolution | steps | wall [s] | peak memory | hole radius [mm] | error | "
          "eroded cells | petals | first erosion [us] | centre deflection [mm] | error | "
          "centre at 30 us [mm] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows + coupled + COUPLED:
        resolution = (f"{row['cells']}² cells ({1e3 * HALF_SIDE / row['cells']:.2f} mm)"
                      if "dx_mm" not in row else f"{row['dx_mm']:g} mm, {row['cells']}² cells")
        first = row.get("first_erosion_time")
        at_30us = row.get("centre_deflection_30us")
        print(f"| {row['method']} | {resolution} | {row.get('steps', '–')} | "
              f"{row['wall_time_s']:.1f} | {memory(row)} | {1e3 * row['hole_radius']:.1f} | "
              f"{100 * row['hole_error']:+.1f}% | {row['eroded_cells']} | {row['petals']} | "
              f"{'–' if first is None else f'{1e6 * first:.1f}'} | "
              f"{1e3 * row['centre_deflection']:.1f} | {100 * row['deflection_error']:+.1f}% | "
              f"{'–' if at_30us is None else f'{1e3 * at_30us:.1f}'} |")
    print("| full SPH | – | – | – | – | not yet available | | | | | | | |")


if __name__ == "__main__":
    main()
