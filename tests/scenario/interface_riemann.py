#!/usr/bin/env python3
"""The acoustic Riemann interface between materials (-sph_interface riemann, and volume: the same
with the volume-weighted pressure term; issue 3 item 3).

1. The bubble wall, 0.5 kg TNT, spherical form, 10 particles per r0, the switch settings
   (tests/scenario/_free_field.py, SWITCH_SETTINGS: all runs here), at 0.25 and
   0.5 ms: with the standard pair terms the outermost products shell holds 5.3-5.6 times the
   pressure inside the bubble and the first two water shells are stretched to 150-320 kg/m^3
   (cavitated); with the Riemann interface the edge is within a factor 1.5 of the inside (1.38,
   0.71 measured) and those water shells stay above 700 kg/m^3 (798-971). Both are asserted, so
   the test also shows what the option changes. The volume interface: edge within a factor 2.5
   (1.87, 1.26 measured), water shells above 700 kg/m^3 (906-964).
2. The axis of the ring form, 1 kg TNT, axisymmetric, r0/6, gauges at 2, 3, 4, 6 r0 on the axis
   and on the equator (the exact solution is spherical, so they must agree): the rms difference
   after the peak, in units of the peak, averaged over the four, falls from 0.0163 to 0.0077
   (asserted: below 0.75 of the standard form's, and the 2 r0 one below 0.015); the volume
   interface 0.0052 (asserted: below 0.75 of the standard form's). (With -sph_axis_form
   conservative: 0.025, 0.014, 0.013.)
3. The TNT-water contact in 1D (the 0.1 m slab detonated at a wall, dx = 0.5 mm, sampled every
   2.5 us from 17.5 to 45 us): the last products particle and the first water particle differ
   in pressure by a factor up to 3.85 with the standard terms, 1.005 and 1.006 with the two
   interfaces (asserted: above 3, below 1.05).
4. 1 vs 2 ranks with the interface (the spherical run of 1): every particle's state at 0.5 ms
   agrees to 1e-11 of each field's largest value (3.2e-13 measured, the pressure)."""
import os
import shutil
import sys

import h5py
import numpy as np

from _free_field import SWITCH_SETTINGS, charge_radius
from _scenario_common import parse_arguments, read_particles, run_undex

args = parse_arguments()
ok = True


def run(name, options, n_ranks=1):
    shutil.rmtree(name, ignore_errors=True)
    run_undex(args, n_ranks, ["-scene", "free_field"] + SWITCH_SETTINGS + options +
              ["-output_dir", name])
    return name


# 1. The bubble wall.
r0 = charge_radius(0.5)
spherical = ["-scene_symmetry", "spherical", "-charge_mass", "0.5", "-sph_dx", f"{r0 / 10:.9g}",
             "-water_box", f"0,{20 * r0:.9g}", "-end_time", "5e-4", "-output_interval", "2.5e-4"]
for interface in ("none", "riemann", "volume"):
    directory = run(f"interface_{interface}", spherical + ["-sph_interface", interface])
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        for frame in sorted(fields["particles"].keys())[1:]:
            group = fields["particles"][frame]
            order = np.argsort(group["position"][:, 0])
            pressure = group["pressure"][...][order]
            density = group["density"][...][order]
            edge = np.nonzero(group["material"][...][order] == 1)[0].max()  # outermost products
            inside = np.median(pressure[edge - 5:edge])
            ratio = pressure[edge] / inside
            water = density[edge + 1:edge + 3]
            print(f"{interface} {frame}: products edge / inside {ratio:.2f}, first water shells "
                  f"{water[0]:.0f}, {water[1]:.0f} kg/m^3")
            if interface == "riemann":
                ok &= 1 / 1.5 < ratio < 1.5 and water.min() > 700.0
            elif interface == "volume":
                ok &= 1 / 2.5 < ratio < 2.5 and water.min() > 700.0
            else:
                ok &= ratio > 3.0 and water.max() < 400.0

# 2. The axis of the ring form.
r0 = charge_radius(1.0)
multiples = [2, 3, 4, 6]
gauges = []
for f in multiples:
    gauges += ["-sph_probe", f"{f * r0:.9g},0,0", "-sph_probe", f"0,{f * r0:.9g},0"]
box = 14 * r0
rings = ["-scene_symmetry", "axisymmetric", "-charge_mass", "1", "-sph_dx", f"{r0 / 6:.9g}",
         "-water_box", f"0,{box:.9g},{-box:.9g},{box:.9g}", "-end_time", "5e-4"] + gauges
mean_rms = {}
for interface in ("none", "riemann", "volume"):
    directory = run(f"interface_axis_{interface}", rings + ["-sph_interface", interface])
    data = np.genfromtxt(os.path.join(directory, "probes.csv"), delimiter=",", names=True)
    rms = []
    for k in range(len(multiples)):
        equator, axis = data[f"p_{2 * k}"], data[f"p_{2 * k + 1}"]
        after = slice(int(np.argmax(equator)), None)
        rms.append(np.sqrt(np.mean((axis[after] - equator[after]) ** 2)) / equator.max())
    mean_rms[interface] = float(np.mean(rms))
    print(f"{interface}: axis vs equator rms after the peak at {multiples} r0: "
          f"{', '.join(f'{v:.3f}' for v in rms)} (mean {mean_rms[interface]:.4f})")
    if interface == "riemann":
        ok &= rms[0] < 0.015
ok &= mean_rms["riemann"] < 0.75 * mean_rms["none"]
ok &= mean_rms["volume"] < 0.75 * mean_rms["none"]

# 3. The TNT-water contact in 1D.
slab = ["-materials", "tnt,water", "-scene_dim", "1", "-charge_shape", "slab", "-charge_radius",
        "0.05", "-charge_center", "0.05,0,0", "-charge_detonation", "plane",
        "-charge_detonation_point", "0,0,0", "-water_box", "0,0.25", "-water_boundary",
        "wall,open", "-sph_dx", "5e-4", "-end_time", "4.5e-5", "-output_interval", "2.5e-6"]
for interface in ("none", "riemann", "volume"):
    directory = run(f"interface_slab_{interface}", slab + ["-sph_interface", interface])
    worst = 1.0
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        for frame in sorted(fields["particles"].keys())[7:]:  # from 17.5 us
            group = fields["particles"][frame]
            order = np.argsort(group["position"][:, 0])
            pressure = group["pressure"][...][order]
            last = np.nonzero(group["material"][...][order] == 0)[0].max()  # tnt is material 0
            pair = sorted([pressure[last], pressure[last + 1]])
            worst = max(worst, pair[1] / pair[0])
    print(f"{interface}: contact pressures differ by a factor up to {worst:.3f}")
    ok &= worst < 1.05 if interface != "none" else worst > 3.0

# 4. 1 vs 2 ranks.
reference, _, _ = read_particles("interface_riemann")
two = run("interface_riemann_two_ranks", spherical + ["-sph_interface", "riemann"], n_ranks=2)
other, _, _ = read_particles(two)
for field in ("x", "vx", "density", "pressure", "energy"):
    difference = np.max(np.abs(reference[field] - other[field])) / np.max(np.abs(reference[field]))
    print(f"1 vs 2 ranks, {field}: {difference:.2e}")
    ok &= difference < 1e-11
sys.exit(0 if ok else 1)
