#!/usr/bin/env python3
"""The same free-field explosion (0.5 kg TNT, 4 particles per charge radius, a gauge at 10
charge radii, the switch settings: tests/scenario/_free_field.py) run in the spherical 1D,
axisymmetric 2D and 3D forms (3D as an octant with symmetry walls through the centre) gives
peak pressures within 5% of each other (issue item 4; docs/verification/free_field.md has the
figures: 4.05%; with the UNDEX settings' constant alpha = 1 the coarse front is smeared by a
quarter and the forms differ by 8.1%), and every form conserves the total energy to 1e-3
(time-integration error only: the ring and shell forms' energy equation is exactly
conservative)."""
import sys

from _free_field import SWITCH_SETTINGS, charge_radius, gauges, run_free_field
from _scenario_common import parse_arguments

args = parse_arguments()
MASS = 0.5
r0 = charge_radius(MASS)
dx, box, end = r0 / 4, 12 * r0, 2.6e-4
common = ["-charge_mass", str(MASS), "-sph_dx", f"{dx:.9g}", "-end_time", str(end)] + \
    gauges(r0, [10])
forms = {
    "spherical": ["-scene_symmetry", "spherical", "-water_box", f"0,{box:.9g}"],
    "axisymmetric": ["-scene_symmetry", "axisymmetric", "-water_box",
                     f"0,{box:.9g},{-box:.9g},{box:.9g}"],
    "3d_octant": ["-scene_dim", "3", "-water_box", f"0,{box:.9g},0,{box:.9g},0,{box:.9g}",
                  "-water_boundary", "wall,open,wall,open,wall,open"],
}
peaks, failed = {}, False
for name, options in forms.items():
    summary = run_free_field(args, common + options, f"forms_{name}", settings=SWITCH_SETTINGS)
    probe = summary["probes"][0]
    peaks[name] = probe["peak_pressure"] - probe["ambient_pressure"]
    energy = summary["budgets"]["energy_change_relative"]
    print(f"{name:13s} P_m {peaks[name]:.4e} Pa  energy change {energy:+.3e}  "
          f"wall {summary['wall_time_s']:.1f} s  particles {summary['particles']}")
    failed = failed or not abs(energy) < 1e-3
spread = max(peaks.values()) / min(peaks.values()) - 1.0
print(f"spread of the three peaks: {100 * spread:.2f}% (limit 5%)")
sys.exit(1 if failed or not spread < 0.05 else 0)
