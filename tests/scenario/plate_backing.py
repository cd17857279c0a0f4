#!/usr/bin/env python3
"""A plate wetted on both sides (-plate_backing water): the fluid pairs across the intact shell cut,
each side's wall layers, springs and wall condition acting on their own side's fluid.

1. Taylor's plate backed by water (-scene plate_wave): the plate is damped by both waters, so its
   velocity is Taylor's v(t) with psi = 2 rho c theta / m (here psi = 4): v_max within 5% at
   c theta / 40 and closer than at c theta / 20; momentum conserved to 1e-10, the coupled energy
   within 1%; no fluid particle crosses the plate.
2. The contact charge of cases/plate_contact at the scenario size, erosion off, backed by water:
   no fluid particle crosses the intact plate (leaked_particles, counted at every list build), the
   coupled energy changes by less than 1%, and the water behind the plate holds the plate back:
   its centre deflection at 0.1 ms is below 0.6 of the void-backed plate's (measured: 0.37).
3. The water-backed contact run on 1 and 2 ranks: the structure history agrees to 1e-10.
"""
import json
import os
import shutil
import sys

import numpy as np

from _scenario_common import parse_arguments, run_undex

args = parse_arguments()
WATER_SOUND_SPEED = 1480.0  # about that of the water at rest: the spacing is c theta / n


def run(name, options, n_ranks=1):
    directory = os.path.abspath(name)
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, options + ["-output_dir", directory, "-progress_interval", "100"])
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)
    history = np.genfromtxt(os.path.join(directory, "structure.csv"), delimiter=",", names=True)
    return summary, history


ok = True
# 1.
decay_time = 1.06e-4
errors = []
for n in (20, 40):
    dx = WATER_SOUND_SPEED * decay_time / n
    summary, _ = run(f"backing_taylor_{n}",
                     ["-scene", "plate_wave", "-sph_density", "continuity", "-plate_backing",
                      "water", "-wave_decay_time", str(decay_time), "-sph_dx", str(dx)])
    taylor = summary["figures"]["taylor"]
    coupled = summary["budgets"]["coupled"]
    leaked = summary["figures"]["structure"]["leaked_particles"]
    errors.append(taylor["v_max_error"])
    print(f"water-backed Taylor, psi = {taylor['psi']:.3g}, c theta / {n}: v_max "
          f"{taylor['v_max']:.4f} m/s, theory {taylor['v_max_taylor']:.4f} m/s "
          f"({100 * taylor['v_max_error']:+.2f}%); momentum {coupled['momentum_error_relative']:.1e}, "
          f"energy {coupled['largest_energy_change_relative']:.1e}, crossed {leaked}")
    ok &= abs(taylor["psi"] - 4.0) < 0.05
    ok &= coupled["momentum_error_relative"] < 1e-10
    ok &= coupled["largest_energy_change_relative"] < 1e-2
    ok &= leaked == 0
ok &= abs(errors[-1]) < 0.05 and abs(errors[-1]) < abs(errors[0])

# 2. and 3.
case = os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml")
small = ["-options_file", case, "-sph_dx", "0.008", "-sph_sponge_width", "0.04",
         "-shell_plate_cells", "24,24", "-end_time", "1e-4", "-output_interval", "5e-5",
         "-fem_erosion_fraction", "0"]
void, _ = run("backing_void", small)
water, history = run("backing_water", small + ["-plate_backing", "water"])
deflection = [s["figures"]["structure"]["centre_deflection_peak"] for s in (void, water)]
leaked = water["figures"]["structure"]["leaked_particles"]
energy = water["budgets"]["coupled"]["largest_energy_change_relative"]
print(f"contact charge: centre deflection void-backed {deflection[0]:.4e} m, water-backed "
      f"{deflection[1]:.4e} m (ratio {deflection[1] / deflection[0]:.3f}); water-backed: crossed "
      f"{leaked}, energy {energy:.1e}")
ok &= leaked == 0 and energy < 1e-2 and deflection[1] < 0.6 * deflection[0]
_, parallel = run("backing_water_np2", small + ["-plate_backing", "water"], n_ranks=2)
worst = 0.0
for column in ("mean_velocity_z", "force_z", "monitor_uz", "momentum_z"):
    scale = max(np.max(np.abs(history[column])), 1e-300)
    worst = max(worst, np.max(np.abs(history[column] - parallel[column])) / scale)
print(f"water-backed, 1 vs 2 ranks: largest relative difference of the structure history {worst:.1e}")
ok &= worst < 1e-10
sys.exit(0 if ok else 1)
