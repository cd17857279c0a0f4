#!/usr/bin/env python3
"""The pressure-load surrogate of cases/plate_contact (cases/plate_contact/surrogate.py --quick:
the quarter plate at 20 x 20 cells under the charge's load law with the water's radiation term, to
0.1 ms), with both footprint treatments (docs/theory/shell.md, "Charge load"):

1. Each run's energy budget closes: kinetic + internal + hourglass = external work within 1e-3 of
   the external work (the plate starts at rest, nothing is damped).
2. The law alone (-shell_charge_footprint cap) bulges the plate away from the charge (the centre's
   deflection is positive, more than the plate's thickness) without eroding a cell by 0.1 ms.
3. The detonation pressure in the footprint (-shell_charge_footprint detonation) punches the
   centre out: cells erode, the first within 30 us (the coupled runs': 26-30 us) and within 2 r0
   of the axis (the footprint, 1.5 r0 from the charge centre, ends 1.04 r0 from the axis: the disc
   shears off at its rim), and the hole's radius lies within 50% of the coupled 3 mm run's
   29.6 mm.
"""
import json
import math
import os
import shutil
import subprocess
import sys

from _scenario_common import parse_arguments

args = parse_arguments()
SCRIPT = os.path.join(args.source_dir, "cases", "plate_contact", "surrogate.py")
R0 = (3.0 * 0.05 / (4.0 * math.pi * 1630.0)) ** (1.0 / 3.0)
failures = []


def check(condition, message):
    print(("ok: " if condition else "FAILED: ") + message)
    if not condition:
        failures.append(message)


def run(footprint):
    out = os.path.abspath(f"plate_surrogate_{footprint}")
    shutil.rmtree(out, ignore_errors=True)
    proc = subprocess.run([sys.executable, SCRIPT, "--undex", args.undex, "--quick", "--footprints",
                           footprint, "--impedances", "water", "--out", out], capture_output=True,
                          text=True, timeout=300)
    if proc.returncode != 0:
        print(proc.stdout[-4000:], proc.stderr[-4000:])
        sys.exit(1)
    with open(os.path.join(out, "surrogate.json")) as handle:
        row = json.load(handle)["surrogate"][0]
    with open(os.path.join(out, f"{footprint}_z1.48e+06", "cells20", "summary.json")) as handle:
        summary = json.load(handle)
    return row, summary


for footprint in ("cap", "detonation"):
    row, summary = run(footprint)
    budget = summary["budgets"]["structure"]
    stored = budget["kinetic_energy"] + budget["internal_energy"] + budget["hourglass_energy"]
    residual = abs(stored - budget["external_work"]) / budget["external_work"]
    check(residual < 1e-3, f"{footprint}: energy budget closes ({residual:.2e} of the external "
          f"work {budget['external_work']:.4g} J)")
    if footprint == "cap":
        check(row["eroded_cells"] == 0, f"cap: no cell eroded by 0.1 ms ({row['eroded_cells']})")
        check(row["centre_deflection"] > 0.003,
              f"cap: the centre bulges away from the charge ({row['centre_deflection']:.4g} m)")
    else:
        eroded = summary["figures"]["structure"]["eroded"]
        check(len(eroded) > 0, f"detonation: cells erode ({len(eroded)})")
        if eroded:
            first = min(eroded, key=lambda record: record["time"])
            x, y = first["centroid"][0], first["centroid"][1]  # (deformed; in-plane about as made)
            distance = math.hypot(x, y)
            check(first["time"] < 30e-6, f"detonation: first erosion at {first['time']:.3g} s")
            check(distance < 2.0 * R0, f"detonation: the first eroded cell is at the footprint "
                  f"(its centroid {distance / R0:.2f} r0 from the axis, the footprint's rim "
                  f"{math.sqrt(1.5 ** 2 - ((R0 + 0.0015) / R0) ** 2):.2f} r0)")
        check(abs(row["hole_radius"] / 0.0296 - 1.0) < 0.5,
              f"detonation: hole radius {1e3 * row['hole_radius']:.1f} mm (coupled 3 mm: 29.6 mm)")

if failures:
    sys.exit(1)
