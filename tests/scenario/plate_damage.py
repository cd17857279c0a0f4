#!/usr/bin/env python3
"""The flat-plate damage study at the test's size (cases/plate_damage/study.py --quick: the coupled
extremes at 6 mm particles and 40 x 40 cells to 60 us on 1 rank; the load-law surrogate at 20 x 20
cells to 0.2 ms):

1. The smallest charge (25 g) three charge radii off the thickest plate (8 mm) bulges it without
   failing it: plastic strain, but below the steel's failure strain, and no cell eroded.
2. The largest charge (100 g) in contact with the thinnest plate (2 mm) perforates it at once: the
   first cell erodes within 30 us and the plate is discing or petalling by 60 us.
3. Both coupled runs: no fluid particle behind the plate and the joint energy budget within 1%.
4. The surrogate with the load prescribed (no radiation term): at a fixed impulse the half-span
   deflection changes by less than 10% over a 4x range of the peak pressure (the plate responds
   to the impulse of a pulse this short), and at a fixed peak it grows about as the impulse
   (log-log slope above 0.8 over a 4x range); with the water's radiation term the same incident
   impulse deflects the plate more the higher its peak (Taylor: a shorter pulse gives more of its
   impulse to the plate), by more than 1.5x over the 4x range. Each run's structural energy
   budget closes to 1e-6 of the external work.
"""
import json
import math
import os
import shutil
import subprocess
import sys

from _scenario_common import parse_arguments

args = parse_arguments()
SCRIPT = os.path.join(args.source_dir, "cases", "plate_damage", "study.py")
FAILURE_STRAIN = 0.26  # the built-in steel's
failures = []


def check(condition, message):
    print(("ok: " if condition else "FAILED: ") + message)
    if not condition:
        failures.append(message)


out = os.path.abspath("plate_damage_quick")
shutil.rmtree(out, ignore_errors=True)
proc = subprocess.run([sys.executable, SCRIPT, "--quick", "--no-docs", "--undex", args.undex,
                       "--mpiexec", args.mpiexec, "--out", out], capture_output=True, text=True,
                      timeout=600)
print(proc.stdout[-6000:])
if proc.returncode != 0:
    print(proc.stderr[-4000:])
    sys.exit(1)
with open(os.path.join(out, "study.json")) as handle:
    result = json.load(handle)

# 1.-3.
barely, perforated = result["coupled"]
check(barely["stage"] == "bulging" and barely["eroded_cells"] == 0,
      f"25 g at 3 r0 on 8 mm: {barely['stage']}, {barely['eroded_cells']} cells eroded")
check(0.0 < barely["max_plastic_strain"] < FAILURE_STRAIN,
      f"25 g at 3 r0 on 8 mm: plastic strain {barely['max_plastic_strain']:.3g} in (0, "
      f"{FAILURE_STRAIN})")
first = perforated["first_erosion_time"]
check(first is not None and first < 30e-6,
      f"100 g in contact on 2 mm: first erosion at {first} s")
check(perforated["stage"] in ("discing", "petalling") and perforated["hole_radius"] > 0.0,
      f"100 g in contact on 2 mm: {perforated['stage']}, hole radius "
      f"{perforated['hole_radius']:.4f} m")
for row in (barely, perforated):
    label = f"{1e3 * row['mass']:g} g on {1e3 * row['thickness']:g} mm"
    check(row["leaked_particles"] == 0, f"{label}: {row['leaked_particles']} leaked particles")
    check(row["energy_change"] < 1e-2, f"{label}: coupled energy change {row['energy_change']:.2e}")

# 4.
rows = result["surrogate"]


def family(name):
    return [row for row in rows if row["family"] == name]


for row in rows:
    check(row["energy_residual"] < 1e-6, f"surrogate {row['family']} a = {row['peak_factor']:g}, "
          f"b = {row['impulse_factor']:g}: energy residual {row['energy_residual']:.1e}")
bare_peak = [row["half_span_deflection_peak"] for row in family("bare_peak")]
spread = (max(bare_peak) - min(bare_peak)) / min(bare_peak)
check(spread < 0.1, f"prescribed load, impulse fixed, peak x4: deflection "
      f"{', '.join(f'{1e3 * value:.1f}' for value in bare_peak)} mm (spread {100 * spread:.1f}%)")
bare_impulse = family("bare_impulse")
slope = math.log(bare_impulse[-1]["half_span_deflection_peak"] /
                 bare_impulse[0]["half_span_deflection_peak"]) / \
    math.log(bare_impulse[-1]["impulse"] / bare_impulse[0]["impulse"])
listed = ", ".join(f"{1e3 * row['half_span_deflection_peak']:.1f}" for row in bare_impulse)
check(slope > 0.8, f"prescribed load, peak fixed, impulse x4: deflection {listed} mm (log-log "
      f"slope {slope:.2f})")
water_peak = family("water_peak")
ratio = water_peak[-1]["half_span_deflection_peak"] / water_peak[0]["half_span_deflection_peak"]
check(ratio > 1.5, f"radiation term, incident impulse fixed, peak x4: deflection x{ratio:.2f}")
if failures:
    sys.exit(1)
