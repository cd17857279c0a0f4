"""Helpers shared by the scenario tests: run undex (optionally under mpiexec) and read its
checkpoint.h5 particle arrays."""
import argparse
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np


def parse_arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--undex", required=True)
    parser.add_argument("--mpiexec", required=True)
    parser.add_argument("--source-dir", required=True)
    return parser.parse_args()


def run_undex(args, n_ranks, options, expect_success=True, timeout=600):
    command = [args.mpiexec, "-n", str(n_ranks), "--oversubscribe", args.undex] + options
    proc = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    if expect_success and proc.returncode != 0:
        print("command failed:", " ".join(command))
        print(proc.stdout[-4000:], proc.stderr[-4000:])
        sys.exit(1)
    return proc


def run_case(args, name, options, n_ranks=1):
    """Runs undex with `options` into the fresh directory NAME (absolute, under the working
    directory) and returns its summary.json and structure.csv (None where the run has no
    structure)."""
    directory = os.path.abspath(name)
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, options + ["-output_dir", directory])
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)
    path = os.path.join(directory, "structure.csv")
    history = (np.genfromtxt(path, delimiter=",", names=True) if os.path.exists(path) else None)
    return summary, history


def read_particles(directory):
    """The particle arrays of directory/checkpoint.h5, keyed by field name, rows sorted by id."""
    with h5py.File(os.path.join(directory, "checkpoint.h5"), "r") as checkpoint:
        fields = {name: checkpoint["particles"][name][...] for name in checkpoint["particles"]}
        time = float(checkpoint.attrs["time"])
        step = int(checkpoint.attrs["step"])
    order = np.argsort(fields["id"], kind="stable")
    return {name: values[order] for name, values in fields.items()}, time, step


def run_killed_and_restarted(args, n_ranks, options, base, kill_after_checkpoint=2):
    """Runs `options` once straight through (into BASE_whole) and once killed by SIGKILL right
    after its kill_after_checkpoint-th checkpoint, then restarted from it (in BASE_killed).
    Returns the two directories and the names of the checkpoint fields that differ."""
    whole, killed = base + "_whole", base + "_killed"
    for directory in (whole, killed):
        shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, n_ranks, options + ["-output_dir", whole])
    crash = run_undex(args, n_ranks, options + ["-output_dir", killed,
                                                "-undex_kill_after_checkpoint",
                                                str(kill_after_checkpoint)],
                      expect_success=False)
    if crash.returncode == 0:
        print(f"np={n_ranks}: the run meant to be killed exited normally")
        sys.exit(1)
    run_undex(args, n_ranks, options + ["-output_dir", killed, "-restart", killed])
    reference, time_a, step_a = read_particles(whole)
    restarted, time_b, step_b = read_particles(killed)
    different = [name for name in reference
                 if reference[name].tobytes() != restarted[name].tobytes()]
    if step_a != step_b or time_a != time_b:
        different.append(f"step/time ({step_a}, {time_a!r}) vs ({step_b}, {time_b!r})")
    return whole, killed, different


# Taylor's plate at three decay times (psi = 0.5, 2, 10), each at two resolutions in particles
# per wave length c theta (docs/theory/coupling.md, "Tests").
TAYLOR_SERIES = ((2.65e-5, (20, 40)), (1.06e-4, (20, 40)), (5.3e-4, (40, 80)))


def taylor_series_ok(run_at):
    """Runs the series through run_at(decay_time, n) -> summary.json and checks it: at the finer
    resolution v_max within 5% of Taylor's and closer than at the coarser, t_peak within 10%; in
    every run the coupled momentum to 1e-10 and the coupled energy within 1%."""
    ok = True
    for decay_time, resolutions in TAYLOR_SERIES:
        errors = []
        for n in resolutions:
            summary = run_at(decay_time, n)
            taylor = summary["figures"]["taylor"]
            coupled = summary["budgets"]["coupled"]
            errors.append(taylor["v_max_error"])
            t_error = taylor["t_peak"] / taylor["t_peak_taylor"] - 1.0
            print(f"psi = {taylor['psi']:.3g}, c theta / {n}: v_max {taylor['v_max']:.4f} m/s, "
                  f"Taylor {taylor['v_max_taylor']:.4f} m/s ({100 * taylor['v_max_error']:+.2f}%);"
                  f" t_peak {100 * t_error:+.1f}%; momentum "
                  f"{coupled['momentum_error_relative']:.1e}, energy "
                  f"{coupled['largest_energy_change_relative']:.1e}")
            ok &= coupled["momentum_error_relative"] < 1e-10
            ok &= coupled["largest_energy_change_relative"] < 1e-2
        ok &= abs(errors[-1]) < 0.05 and abs(errors[-1]) < abs(errors[0])
        ok &= abs(t_error) < 0.10
    return ok
