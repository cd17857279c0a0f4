#!/usr/bin/env python3
"""Taylor's plate (-scene plate_wave): a plane exponential wave p = P exp(-t/theta) at an
acoustic amplitude (10 MPa) onto an air-backed free steel plate (1 cm, m = 78.5 kg/m^2) through
the SPH-FEM glue interface.

1. The plate's largest velocity against Taylor's v_max = (2 P theta / m) psi^(-psi/(psi - 1)) at
   psi = 0.5, 2 and 10 (theta = 26.5, 106, 530 us): within 5% at the finest resolution run here
   (c theta / 40 particles for psi = 0.5 and 2, c theta / 80 for psi = 10), and closer at the finer
   than at the coarser resolution (measured about +2.4 / +1.0%, +3.1 / +1.9%, +5.2 / +1.9%); the
   time of the peak (the plate's pressure back to ambient: the water cavitates) within 10% of
   theta ln(psi) / (psi - 1).
2. The coupled momentum (fluid + plate + lost) is conserved to 1e-10 of the wave's momentum and the
   coupled energy (fluid, plate, lost, interface compression) changes by less than 1% over the run.
3. A rigid wall (-cpl_structure rigid) and a very heavy FEM plate (100 times steel's density,
   psi = 0.02) see the reflected pressure 2P within 3% at c theta / 80.
4. 1 and 2 ranks give the same plate history to 1e-10.
"""
import json
import math
import os
import shutil
import sys

import numpy as np

from _scenario_common import parse_arguments, run_undex, taylor_series_ok

args = parse_arguments()
WATER_SOUND_SPEED = 1480.0  # about that of the water at rest: the spacing is c theta / n


def run(name, options, n_ranks=1):
    directory = os.path.abspath(name)
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, ["-scene", "plate_wave", "-sph_density", "continuity",
                              "-output_dir", directory] + options)
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)
    history = np.genfromtxt(os.path.join(directory, "structure.csv"), delimiter=",", names=True)
    return summary, history


ok = True
# 1. and 2.
ok &= taylor_series_ok(
    lambda decay_time, n: run(f"taylor_{decay_time:g}_{n}",
                              ["-wave_decay_time", str(decay_time),
                               "-sph_dx", str(WATER_SOUND_SPEED * decay_time / n)])[0])

# 3.
dx = WATER_SOUND_SPEED * 1e-4 / 80
for name, options in (("rigid", ["-cpl_structure", "rigid"]),
                      ("heavy", ["-material_steel_rho", "785000"])):
    summary, _ = run(f"taylor_wall_{name}", options + ["-sph_dx", str(dx), "-end_time", "4e-5"])
    ratio = summary["figures"]["taylor"]["wall_pressure_ratio"]
    print(f"{name}: peak wall pressure / 2P = {ratio:.4f}")
    ok &= abs(ratio - 1.0) < 0.03

# 4.
_, one = run("taylor_np1", [])
_, two = run("taylor_np2", [], n_ranks=2)
for column in ("mean_velocity_z", "force_z", "momentum_z", "energy"):
    scale = max(np.max(np.abs(one[column])), 1e-300)
    difference = np.max(np.abs(one[column] - two[column])) / scale
    print(f"1 vs 2 ranks, {column}: {difference:.1e}")
    ok &= len(one) == len(two) and difference < 1e-10
sys.exit(0 if ok else 1)
