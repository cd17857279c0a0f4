#!/usr/bin/env python3
"""The same free-field explosion (0.5 kg TNT, 4 particles per charge radius, a gauge at 10
charge radii, the switch settings: tests/scenario/_free_field.py) run in the spherical 1D,
axisymmetric 2D and 3D forms (3D as an octant with symmetry walls through the centre) gives
peak pressures within 5% of each other (issue item 4; docs/verification/free_field.md has the
figures: 4.32%, 4.05% with -sph_axis_form conservative; with the UNDEX settings' constant
alpha = 1 the coarse front is smeared by a quarter and the forms differ by 8.1%), and the total energy is conserved to 1e-3 (time-integration
error only) by the spherical and 3D forms and by the axisymmetric form with
-sph_axis_form conservative, whose energy equation is exactly conservative. The axisymmetric
default (-sph_axis_form compatible) gives up exactness within 2h of the axis for the right hoop
work there: its energy change less the conservative form's, a discretisation error, falls with
the resolution (measured -2.80e-2 at 4 and -7.49e-3 at 8 particles per radius, order 1.9;
-1.91e-3 at 16): asserted, at 4 and 8, an order above 1.5."""
import math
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
    failed = failed or (name != "axisymmetric" and not abs(energy) < 1e-3)
spread = max(peaks.values()) / min(peaks.values()) - 1.0
print(f"spread of the three peaks: {100 * spread:.2f}% (limit 5%)")

# The axisymmetric form's energy: exact with the conservative axis form; the compatible form's
# defect converges.
defects = []
for level in (4, 8):
    changes = {}
    for axis_form in ("conservative", "compatible"):
        at_level = [f"{r0 / level:.9g}" if k > 0 and common[k - 1] == "-sph_dx" else value
                    for k, value in enumerate(common)]
        summary = run_free_field(args, at_level + forms["axisymmetric"] +
                                 ["-sph_axis_form", axis_form],
                                 f"forms_axisymmetric_{level}_{axis_form}",
                                 settings=SWITCH_SETTINGS)
        changes[axis_form] = summary["budgets"]["energy_change_relative"]
    defects.append(changes["compatible"] - changes["conservative"])
    print(f"axisymmetric r0/{level}: energy change {changes['conservative']:+.3e} (conservative), "
          f"{changes['compatible']:+.3e} (compatible); defect {defects[-1]:+.3e}")
    failed = failed or not abs(changes["conservative"]) < 1e-3
order = math.log2(abs(defects[0] / defects[1]))
print(f"order of the compatible form's energy defect: {order:.2f} (limit > 1.5)")
sys.exit(1 if failed or not spread < 0.05 or not order > 1.5 else 0)
