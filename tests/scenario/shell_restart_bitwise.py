#!/usr/bin/env python3
"""The shell scene, with either shell solver: a run killed (SIGKILL) right after a checkpoint and
restarted with -restart ends exactly as a run never interrupted -- every frame of fields.h5, the
final checkpoint state (/shell or /sph_shell) and the summary figures bit for bit -- on 1 and on 2
ranks. The FEM plate erodes (36 cells by the end) so the eroded flags, records and energies cross
the restart too; the SPH plate's bonds break (146 by the end, from 0.71 ms), so its bond states
and stress points' histories do, with the corrected and with the quadratic-fit gradients (the
latter rebuilt at the cracks after the restart)."""
import json
import os
import shutil
import sys

import h5py

from _scenario_common import parse_arguments, run_undex

args = parse_arguments()
scene = ["-scene", "shell", "-end_time", "0.002", "-output_interval", "0.0005",
         "-checkpoint_interval", "0.0003", "-shell_plate_size", "0.5,0.5", "-shell_plate_cells",
         "10,10", "-shell_part_plate_thickness", "0.005", "-shell_initial_velocity", "0,0,100",
         "-shell_bc_edge_xmin", "clamped", "-shell_bc_edge_xmax", "clamped", "-shell_bc_edge_ymin",
         "clamped", "-shell_bc_edge_ymax", "clamped", "-shell_pressure", "1e5",
         "-shell_pressure_history", "exponential", "-shell_pressure_time", "0.0005",
         "-material_steel_failure_d1", "0.05"]


def read_h5(path):
    """Every dataset of an HDF5 file as bytes, keyed by its path."""
    datasets = {}
    with h5py.File(path, "r") as handle:
        handle.visititems(lambda name, item: datasets.__setitem__(name, item[...].tobytes())
                          if isinstance(item, h5py.Dataset) else None)
    return datasets


failures = 0
# (sph-quadratic: the SPH shell's quadratic-fit gradients, rebuilt at the cracks after the restart)
for model, n_ranks in (("fem", 1), ("fem", 2), ("sph", 1), ("sph", 2), ("sph-quadratic", 1),
                       ("sph-quadratic", 2)):
    base = f"shell_restart_{model}_np{n_ranks}"
    options = scene + ["-cpl_structure", model.split("-")[0]]
    if model == "sph-quadratic":
        options += ["-sph_shell_gradient", "quadratic"]
    whole, killed = base + "_whole", base + "_killed"
    for directory in (whole, killed):
        shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, options + ["-output_dir", whole])
    # (the SPH plate's bonds break from 0.71 ms: killed after the checkpoint at 0.9 ms, the broken
    # bonds cross the restart)
    kill_after = "2" if model == "fem" else "3"
    crash = run_undex(args, n_ranks, options + ["-output_dir", killed,
                                              "-undex_kill_after_checkpoint", kill_after],
                      expect_success=False)
    if crash.returncode == 0:
        print(f"{model} np={n_ranks}: the run meant to be killed exited normally")
        sys.exit(1)
    with h5py.File(os.path.join(killed, "checkpoint.h5"), "r") as checkpoint:
        crash_time = float(checkpoint.attrs["time"])
    run_undex(args, n_ranks, options + ["-output_dir", killed, "-restart", killed])
    different = []
    for name in ("fields.h5", "checkpoint.h5"):
        reference = read_h5(os.path.join(whole, name))
        restarted = read_h5(os.path.join(killed, name))
        if sorted(reference) != sorted(restarted):
            different.append(f"{name}: datasets {sorted(set(reference) ^ set(restarted))}")
        different += [f"{name}:{key}" for key in reference
                      if key in restarted and reference[key] != restarted[key]]
    summaries = [json.load(open(os.path.join(d, "summary.json"))) for d in (whole, killed)]
    for key in ("steps", "final_time"):
        if summaries[0][key] != summaries[1][key]:
            different.append(f"summary.json:{key}")
    for section in ("budgets", "figures"):
        if summaries[0][section]["structure"] != summaries[1][section]["structure"]:
            different.append(f"summary.json:{section}.structure")
    figures = summaries[0]["figures"]["structure"]
    # What must cross the restart: eroded cells (FEM), bonds broken before the checkpoint (SPH).
    if model == "fem":
        crossing = figures["eroded_cells"]
    else:
        crossing = figures["broken_bonds"] if figures["first_break_time"] < crash_time else 0
    print(f"{model} np={n_ranks}: killed after the checkpoint at t = {crash_time:.6g}; "
          f"{summaries[0]['steps']} steps, {'eroded' if model == 'fem' else 'broken bonds'} "
          f"{crossing}; differing: {different or 'none'}")
    if different or not crossing > 0:
        failures += 1
sys.exit(1 if failures else 0)
