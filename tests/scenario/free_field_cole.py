#!/usr/bin/env python3
"""Free-field verification (issue item 7) at test size: 0.5 kg TNT in the spherical form with the
UNDEX settings, gauges at 10, 15, 20 and 25 charge radii, at 20 and 40 particles per charge
radius, against the converged solution of the same equations by an independent Lagrangian code
(tests/scenario/_free_field.py, REFERENCE_*) and against Cole's law. Asserted:

- the peak overpressure approaches the reference with resolution at every gauge (its error
  falls from 20 to 40 per radius) and is within 10% of it at 40 per radius (measured: -4.2,
  -5.6, -6.9, -8.2%);
- theta within 10% of the reference's at 40 per radius at every gauge (measured: +0.9, +2.0,
  +2.0, +2.3%), and within 25% of Cole's;
- P_m within 10% of Cole's at 10 r0. Beyond, the reference itself (this water model) lies -6.4,
  -11.0 and -13.8% below Cole at 15, 20 and 25 r0: docs/verification/free_field.md.
- With the Tait water (-material_water_eos tait), whose converged model lies inside Cole's band
  at all four gauges: the P_m error against Cole at 15, 20 and 25 r0 falls from 20 to 40 per
  radius (measured: -14.8 -> -8.5, -19.6 -> -13.2, -23.2 -> -16.6%; 80 and 160 per radius reach
  -4.0 / -8.3 / -11.5 and -1.0 / -4.9 / -7.8%), P_m within 10% of Cole at 10 and 15 r0 and theta
  within 25% at all four at 40 per radius (-0.6, -8.5%; theta -5.9 / +0.5 / +4.3 / +7.5%)."""
import sys

from _free_field import (REFERENCE_PEAK, REFERENCE_RADII, REFERENCE_THETA, charge_radius,
                         gauges, run_free_field)
from _scenario_common import parse_arguments

args = parse_arguments()
MASS = 0.5
r0 = charge_radius(MASS)
errors = {}
failed = False


def spherical_run(per_radius):
    """The spherical free-field run at `per_radius` particles per charge radius."""
    return ["-scene_symmetry", "spherical", "-charge_mass", str(MASS),
            "-sph_dx", f"{r0 / per_radius:.9g}", "-water_box", f"0,{45 * r0:.9g}",
            "-end_time", "1.1e-3"] + gauges(r0, REFERENCE_RADII)


for per_radius in (20, 40):
    summary = run_free_field(args, spherical_run(per_radius), f"cole_{per_radius}")
    rows = []
    for k, (probe, cole) in enumerate(zip(summary["probes"], summary["figures"]["cole"])):
        peak = probe["peak_pressure"] - probe["ambient_pressure"]
        theta = probe.get("decay_time")
        peak_error = peak / REFERENCE_PEAK[k] - 1.0
        theta_error = None if theta is None else theta / REFERENCE_THETA[k] - 1.0
        rows.append((peak_error, theta_error, cole["peak_error"], cole["decay_error"]))
        theta_text = "not decayed" if theta is None else f"{100 * theta_error:+.1f}%"
        print(f"{per_radius:3d} per r0, {REFERENCE_RADII[k]} r0: vs reference P_m "
              f"{100 * peak_error:+.1f}% theta {theta_text}; vs Cole P_m "
              f"{100 * cole['peak_error']:+.1f}% theta {100 * cole['decay_error']:+.1f}%")
    errors[per_radius] = rows
for k, radii in enumerate(REFERENCE_RADII):
    coarse, fine = errors[20][k], errors[40][k]
    if not abs(fine[0]) < abs(coarse[0]):
        print(f"{radii} r0: the peak error against the reference did not fall with resolution")
        failed = True
    if not abs(fine[0]) < 0.10:
        print(f"{radii} r0: P_m outside 10% of the reference")
        failed = True
    if fine[1] is None or not abs(fine[1]) < 0.10 or not abs(fine[3]) < 0.25:
        print(f"{radii} r0: theta outside 10% of the reference or 25% of Cole")
        failed = True
if not abs(errors[40][0][2]) < 0.10:
    print("10 r0: P_m outside 10% of Cole")
    failed = True
tait = {}
for per_radius in (20, 40):
    options = spherical_run(per_radius) + ["-material_water_eos", "tait"]
    cole = run_free_field(args, options, f"cole_tait_{per_radius}")["figures"]["cole"]
    tait[per_radius] = [(entry["peak_error"], entry["decay_error"]) for entry in cole]
    print(f"Tait water, {per_radius} per r0, vs Cole: P_m "
          f"{' / '.join(f'{100 * peak:+.1f}' for peak, _ in tait[per_radius])}%, theta "
          f"{' / '.join(f'{100 * theta:+.1f}' for _, theta in tait[per_radius])}%")
for k, radii in enumerate(REFERENCE_RADII):
    peak, theta = tait[40][k]
    if radii > 10 and not abs(peak) < abs(tait[20][k][0]):
        print(f"Tait water, {radii} r0: the P_m error against Cole did not fall with resolution")
        failed = True
    if (radii <= 15 and not abs(peak) < 0.10) or theta is None or not abs(theta) < 0.25:
        print(f"Tait water, {radii} r0: P_m outside 10% or theta outside 25% of Cole")
        failed = True
sys.exit(1 if failed else 0)
