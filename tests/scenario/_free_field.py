"""Shared by the free-field scenario tests: the UNDEX settings, TNT charge radii, and a run of
the free_field scene that returns its summary.json."""
import json
import math
import os
import shutil

from _scenario_common import run_undex

TNT_DENSITY = 1630.0  # kg/m^3, the built-in tnt's rho0
# The settings the free-field verification uses (docs/verification/free_field.md).
UNDEX_SETTINGS = ["-sph_density", "continuity", "-progress_interval", "1000"]
# With the viscosity switch (alpha down to 0.4 away from compressions): sharper weak shocks at a
# coarse resolution, but a front overshoot that does not vanish with resolution (the former
# UNDEX settings; docs/verification/free_field.md). The tests that compare two variants at equal
# settings (the three forms, the interface treatments) keep the values they were measured with.
SWITCH_SETTINGS = UNDEX_SETTINGS + ["-sph_av_switch", "-sph_av_alpha_min", "0.4"]


# 0.5 kg TNT at 10, 15, 20, 25 r0 solved by an independent 1D spherical Lagrangian
# finite-difference code with the same JWL, programmed burn and polynomial water
# (`/usr/bin/python3 bench/verification/lagrange_sphere.py --cells-per-r0 800`, 361 s): peak
# overpressure [Pa] and theta [s], within 0.4-0.9% (P_m) and 0.1% (theta) of that code's own
# converged limit. It is what the SPH solution converges to; Cole's law is measured data.
REFERENCE_RADII = [10, 15, 20, 25]
REFERENCE_PEAK = [109.55e6, 63.54e6, 43.58e6, 32.72e6]
REFERENCE_THETA = [57.21e-6, 68.88e-6, 77.76e-6, 84.72e-6]


def charge_radius(mass):
    """The radius [m] of a TNT sphere of `mass` kg."""
    return (3.0 * mass / (4.0 * math.pi * TNT_DENSITY)) ** (1.0 / 3.0)


def run_free_field(args, options, directory, n_ranks=1, settings=None):
    """Runs the free_field scene with `options` (plus `settings`, by default the UNDEX settings)
    into `directory`; returns its summary.json as a dict."""
    shutil.rmtree(directory, ignore_errors=True)
    settings = UNDEX_SETTINGS if settings is None else settings
    run_undex(args, n_ranks, ["-scene", "free_field"] + settings + options +
              ["-output_dir", directory])
    with open(os.path.join(directory, "summary.json")) as summary:
        return json.load(summary)


def gauges(radius, multiples):
    """-sph_probe options for gauges at the given multiples of the charge radius on the x axis
    (the equator of an axisymmetric run)."""
    options = []
    for multiple in multiples:
        options += ["-sph_probe", f"{multiple * radius:.9g},0,0"]
    return options
