#!/usr/bin/env python3
"""Full SPH: the SPH shell coupled to the fluid (-cpl_structure sph; docs/theory/coupling.md, "The
SPH shell: normal flux").

1. Taylor's plate (-scene plate_wave, a 10 MPa exponential wave onto an air-backed free 1 cm steel
   plate): the plate's largest velocity against Taylor's at psi = 0.5, 2 and 10, within 5% at the
   finer of two resolutions and closer there than at the coarser (measured +2.52 / +0.93%,
   +3.14 / +1.94%, +5.43 / +1.91%); the time of the peak within 10% (-0.2 / -2.1%, +6.0 / -1.7%,
   -13.7 / -7.1%: the coarse psi = 10 run is outside, the finer inside).
2. The coupled momentum (fluid + shell + lost) conserved to 1e-10 of the wave's and the coupled
   energy within 1% over each of those runs (measured below 4.8e-4).
3. A very heavy plate (100 times steel's density, psi = 0.02) sees the reflected pressure 2P
   within 3% (measured +0.35%).
4. 1 and 2 ranks give the same plate history to 1e-10.
5. A contact charge on the clamped plate (the plate_contact case at 8 mm for 0.1 ms): with failure
   off (-sph_shell_failure_fraction 0) the products at GPa stay in front of the intact plate (no
   fluid particle behind it at any step) and the coupled energy changes by less than 1%; with
   failure, particles fail at the centre, their cells open and their interface particles go (the
   fluid passes), the hole and the damage stage are reported, 1 and 2 ranks agree to 1e-10 with
   the same failed particles.
6. Pressure on both faces (-plate_backing water): Taylor's plate damped by both waters (psi = 4)
   within 5% at c theta / 40 (measured +1.78%) with no fluid particle crossing it; the intact
   plate under the contact charge held back by the water behind it (centre deflection at 0.1 ms
   below 0.6 of the void-backed plate's; measured 0.38, the FEM shell's 0.37), none crossing.
"""
import math
import os
import sys

import numpy as np

from _scenario_common import parse_arguments, run_case, taylor_series_ok

args = parse_arguments()
WATER_SOUND_SPEED = 1480.0  # about that of the water at rest: the spacing is c theta / n
THICKNESS = 0.01  # the scene's plate
COLUMN = 4  # the scene's default column width in particles


def run(name, options, n_ranks=1):
    return run_case(args, name, options + ["-cpl_structure", "sph"], n_ranks)


def wave(name, dx, options, n_ranks=1):
    # (the SPH shell refuses a part thicker than it is wide: the column at least 1.2 t across)
    across = max(COLUMN, math.ceil(1.2 * THICKNESS / dx))
    return run(name, ["-scene", "plate_wave", "-sph_density", "continuity", "-sph_dx", str(dx),
                      "-wave_column_particles", str(across)] + options, n_ranks)


def agree(one, two, columns):
    good = len(one) == len(two)
    for column in columns:
        scale = max(np.max(np.abs(one[column])), 1e-300)
        difference = np.max(np.abs(one[column] - two[column])) / scale if good else math.inf
        print(f"1 vs 2 ranks, {column}: {difference:.1e}")
        good &= difference < 1e-10
    return good


ok = True
# 1. and 2.
ok &= taylor_series_ok(
    lambda decay_time, n: wave(f"sph_taylor_{decay_time:g}_{n}", WATER_SOUND_SPEED * decay_time / n,
                               ["-wave_decay_time", str(decay_time)])[0])

# 3.
summary, _ = wave("sph_taylor_heavy", WATER_SOUND_SPEED * 1e-4 / 80,
                  ["-material_steel_rho", "785000", "-end_time", "4e-5"])
ratio = summary["figures"]["taylor"]["wall_pressure_ratio"]
print(f"heavy SPH plate: peak wall pressure / 2P = {ratio:.4f}")
ok &= abs(ratio - 1.0) < 0.03

# 4.
_, one = wave("sph_taylor_np1", WATER_SOUND_SPEED * 1e-4 / 20, [])
_, two = wave("sph_taylor_np2", WATER_SOUND_SPEED * 1e-4 / 20, [], n_ranks=2)
ok &= agree(one, two, ("mean_velocity_z", "force_z", "momentum_z", "energy"))

# 5.
case = os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml")
small = ["-options_file", case, "-sph_dx", "0.008", "-sph_sponge_width", "0.04",
         "-shell_plate_cells", "24,24", "-end_time", "1e-4", "-output_interval", "5e-5"]
summary, _ = run("sph_contact_intact", small + ["-sph_shell_failure_fraction", "0"])
structure = intact = summary["figures"]["structure"]
energy = summary["budgets"]["coupled"]["largest_energy_change_relative"]
print(f"intact SPH plate: {structure['leaked_particles']} particles behind the wall, energy "
      f"{energy:.1e}, centre deflection {structure['centre_deflection_peak']:.4f} m, stage "
      f"{structure['damage_stage']}, peak wall pressure {structure['peak_wall_pressure']:.3e} Pa")
ok &= structure["leaked_particles"] == 0 and energy < 1e-2
ok &= structure["failed_particles"] == 0 and structure["damage_stage"] == "bulging"
one_summary, one = run("sph_contact_np1", small)
two_summary, two = run("sph_contact_np2", small, n_ranks=2)
structure = one_summary["figures"]["structure"]
print(f"tearing SPH plate: {structure['failed_particles']} particles failed, "
      f"{structure['broken_bonds']} bonds broken, {structure['open_cells']} cells open, "
      f"{structure['interface_particles_removed']} interface particles removed, hole radius "
      f"{structure['hole_radius']:.4f} m, {structure['petals']} petals "
      f"({structure['damage_stage']}), first break {structure['first_break_time']:.3e} s at "
      f"{structure['first_break_position']}, {structure['leaked_particles']} leaked")
ok &= structure["failed_particles"] > 0 and structure["interface_particles_removed"] > 0
ok &= structure["hole_radius"] > 0 and structure["damage_stage"] in ("discing", "petalling")
ok &= math.hypot(*structure["first_break_position"][:2]) < 0.02  # (at the charge's axis)
ok &= agree(one, two, ("mean_velocity_z", "force_z", "monitor_uz", "energy"))
ok &= one_summary["figures"]["structure"]["failed_particles"] == \
    two_summary["figures"]["structure"]["failed_particles"]

# 6.
summary, _ = wave("sph_backing_taylor", WATER_SOUND_SPEED * 1.06e-4 / 40,
                  ["-plate_backing", "water", "-wave_decay_time", "1.06e-4"])
taylor = summary["figures"]["taylor"]
leaked = summary["figures"]["structure"]["leaked_particles"]
print(f"water-backed SPH plate, psi = {taylor['psi']:.3g}: v_max error "
      f"{100 * taylor['v_max_error']:+.2f}%, crossed {leaked}")
ok &= abs(taylor["psi"] - 4.0) < 0.05 and abs(taylor["v_max_error"]) < 0.05 and leaked == 0
void_deflection = intact["centre_deflection_peak"]
summary, _ = run("sph_contact_backed", small + ["-sph_shell_failure_fraction", "0",
                                                "-plate_backing", "water"])
structure = summary["figures"]["structure"]
ratio = structure["centre_deflection_peak"] / void_deflection
print(f"water-backed intact SPH plate: deflection ratio to the void-backed {ratio:.3f}, crossed "
      f"{structure['leaked_particles']}")
ok &= ratio < 0.6 and structure["leaked_particles"] == 0
sys.exit(0 if ok else 1)
