#!/usr/bin/env python3
"""A planar shock in the polynomial water against its exact Rankine-Hugoniot jump (issue 3 item 7,
the water shock the free-field gauges measure). Two streams of water at 1 atm collide at +-u
(1000 particles on [-0.5, 0], continuity density, the UNDEX settings, to 0.1 ms): the water
between the two shocks is at rest at the jump's pressure p1, which the exact jump of a piston
at u into water at rest gives (solved here from the polynomial EOS). Asserted, at u = 30, 65
and 150 m/s (p1 = 46.9, 107, 278 MPa): the plateau within 0.3% of p1 (measured: -0.000, +0.032,
+0.108%) and the front's largest pressure within 0.5, 0.5 and 2% of the plateau (measured: +0.08,
+0.19, +0.94%). With the viscosity
switch the front overshoots (alpha_min 0.4: +5.0% at 30 m/s; docs/verification/free_field.md
section 1), which this test would catch in the UNDEX settings."""
import os
import shutil
import sys

import h5py
import numpy as np

from _free_field import UNDEX_SETTINGS
from _scenario_common import parse_arguments, run_undex

# The built-in polynomial water (src/materials/material_library.cpp).
RHO0, A1, A2, A3, B0, B1 = 1000.0, 2.19e9, 9.224e9, 8.767e9, 0.4934, 1.3937
P0 = 101325.0


def polynomial_pressure(mu, energy):
    return mu * (A1 + mu * (A2 + mu * A3)) + (B0 + B1 * mu) * RHO0 * energy


def rankine_hugoniot(piston):
    """p1 behind a shock driven at `piston` m/s into water at rest at (RHO0, P0)."""
    e0 = P0 / (B0 * RHO0)

    def mismatch(mu):
        shock_speed = piston * (1.0 + mu) / mu
        p1 = P0 + RHO0 * shock_speed * piston
        e1 = e0 + 0.5 * (p1 + P0) * mu / (RHO0 * (1.0 + mu))
        return polynomial_pressure(mu, e1) - p1, p1

    low, high = 1e-8, 1.0
    for _ in range(200):
        middle = 0.5 * (low + high)
        if mismatch(middle)[0] > 0.0:
            high = middle
        else:
            low = middle
    return mismatch(0.5 * (low + high))[1]


args = parse_arguments()
limits = {30.0: 0.005, 65.0: 0.005, 150.0: 0.02}
failed = False
for speed, overshoot_limit in limits.items():
    directory = f"water_shock_{speed:g}"
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, 1, ["-scene", "shock_tube", "-shock_tube_left", f"1000,{speed:g},{P0:g}",
                        "-shock_tube_right", f"1000,{-speed:g},{P0:g}", "-shock_tube_left_material",
                        "water", "-shock_tube_right_material", "water", "-shock_tube_x0", "0",
                        "-shock_tube_range", "-0.5,0.5", "-shock_tube_n_left", "1000",
                        "-end_time", "1e-4", "-output_interval", "1e-4", "-output_dir",
                        directory] + UNDEX_SETTINGS)
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        last = fields["particles"][sorted(fields["particles"].keys())[-1]]
        x, p = last["position"][:, 0], last["pressure"][...]
    # Away from the collision point (its start-up error) and from the fronts (at |x| > 0.15 m).
    plateau = float(np.median(p[(np.abs(x) > 0.04) & (np.abs(x) < 0.1)]))
    exact = rankine_hugoniot(speed)
    plateau_error = plateau / exact - 1.0
    overshoot = float(p.max()) / plateau - 1.0
    print(f"u = {speed:g} m/s: exact p1 {exact / 1e6:.3f} MPa, plateau {plateau / 1e6:.3f} MPa "
          f"({100 * plateau_error:+.3f}%), front maximum {100 * overshoot:+.2f}% over the plateau "
          f"(limit {100 * overshoot_limit:g}%)")
    failed = failed or not abs(plateau_error) < 3e-3 or not overshoot < overshoot_limit
sys.exit(1 if failed else 0)
