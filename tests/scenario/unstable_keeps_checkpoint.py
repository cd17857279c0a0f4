#!/usr/bin/env python3
"""A run that goes unstable (a strong shock tube without artificial viscosity) stops with exit
status 1 and one error line naming the particle, its position, the step and the time, and keeps
its last good checkpoint: finite fields, written before the failure, from which a run with
viscosity restored continues to its end. A coupled run that goes unstable while staying finite
(100 g of TNT on a 2 mm plate at 8 mm particles: the plate light against the water's added mass,
the energy growing a thousandfold by 0.4 ms) stops once its coupled energy has changed by more
than -cpl_energy_limit, naming the time and the particle of the highest pressure, and keeps the
checkpoint before."""
import math
import os
import re
import shutil
import sys

import h5py
import numpy as np

from _scenario_common import parse_arguments, read_particles, run_undex

args = parse_arguments()
directory = "unstable_run"
shutil.rmtree(directory, ignore_errors=True)
tube = ["-scene", "shock_tube", "-shock_tube_n_left", "100", "-shock_tube_left", "1,0,1000",
        "-shock_tube_right", "1,0,0.001", "-sph_cfl", "0.9", "-sph_density", "continuity",
        "-checkpoint_interval", "0.0005", "-output_dir", directory, "-end_time", "0.006"]


def instability_line(options, pattern, what):
    """Runs undex expecting exit 1 and exactly one error line matching pattern: its match."""
    crash = run_undex(args, 1, options, expect_success=False)
    errors = [line for line in (crash.stdout + crash.stderr).splitlines()
              if line.startswith("undex: error:")]
    match = re.match(pattern, errors[0]) if len(errors) == 1 else None
    if crash.returncode != 1 or not match:
        print(f"{what}: expected exit 1 and one instability line, got", crash.returncode, errors)
        sys.exit(1)
    return match


match = instability_line(tube + ["-sph_av_alpha", "0", "-sph_av_beta", "0"],
                         r"^undex: error: unstable at step (\d+), t = ([0-9.e+-]+): particle \d+ "
                         r"at \(.*\) has .*; the last good checkpoint is kept$", "shock tube")
failure_step, failure_time = int(match.group(1)), float(match.group(2))
fields, time, step = read_particles(directory)
# The physical state must be finite (other fields, e.g. a lighting time, may be +inf by design).
state_fields = ("x", "y", "z", "vx", "vy", "vz", "mass", "density", "energy", "smoothing_length",
                "pressure", "sound_speed", "ax", "ay", "az", "density_rate", "energy_rate")
finite = all(np.all(np.isfinite(fields[name])) for name in state_fields)
print(f"failed at step {failure_step}, t = {failure_time}; checkpoint at step {step}, t = {time}; "
      f"finite: {finite}")
if not (finite and step < failure_step and time < failure_time):
    sys.exit(1)
# The kept state is good: with the viscosity back on, the run continues from it to the end.
run_undex(args, 1, tube + ["-restart", directory])
_, final_time, _ = read_particles(directory)
print(f"restarted with viscosity: reached t = {final_time}")
if not math.isclose(final_time, 0.006, rel_tol=1e-9):
    sys.exit(1)

coupled = "unstable_coupled"
shutil.rmtree(coupled, ignore_errors=True)
light = ["-options_file", os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml"),
         "-charge_mass", "0.1", "-shell_part_plate_thickness", "0.002", "-sph_dx", "0.008",
         "-sph_sponge_width", "0.04", "-end_time", "4e-4", "-checkpoint_interval", "5e-6",
         "-output_dir", coupled]
match = instability_line(light, r"^undex: error: unstable at step \d+, t = ([0-9.e+-]+): the "
                         r"coupled energy has changed by ([0-9.e+-]+) of its initial value, above "
                         r"-cpl_energy_limit = 0.25; fluid particle \d+ at \(.*\) has the "
                         r"highest pressure, .* Pa; the last good checkpoint is kept", "coupled")
failure_time, change = float(match.group(1)), float(match.group(2))
with h5py.File(os.path.join(coupled, "checkpoint.h5"), "r") as checkpoint:
    kept = float(checkpoint.attrs["time"])
print(f"coupled: stopped at t = {failure_time:.4g} with the energy changed by {change:.3g}; "
      f"checkpoint at t = {kept:.4g}")
sys.exit(0 if 0.25 < change < 1.0 and kept < failure_time < 2e-5 else 1)
