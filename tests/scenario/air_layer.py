#!/usr/bin/env python3
"""Air above the free surface (-air_layer, issue 3 item 5), in the two forms that hold the 1:833
density jump: the number-density multiphase form (-sph_density number, planar) and the volume
Riemann interface with continuity density (-sph_interface volume, planar and axisymmetric; the
axisymmetric box is open at its outer radius, where -sph_open_pressure gives the air the
ambient pressure outside). A 1 cm TNT charge 15 cm below the surface of a 20 cm deep water box
(planar: a 30 cm wide box with walls and a cylinder charge; axisymmetric: a sphere on the axis in
a cylinder of radius 15 cm), 5 cm of air (1.2 kg/m^3, 1 atm) above it, 2.5 mm spacing. Asserted
for each:

- the density jump at rest stays at rest until the shock comes (air |v| < 1e-4 m/s at 20 us;
  the shock reaches the surface at about 55 us);
- the surface acts as the free surface it is: at a gauge 2 cm below it, the shock's peak and the
  time from the peak to the cut-off by the reflected tension wave are within 5% and 10% of the
  same box with an open top and no air (continuity density, where an open side is a free
  surface);
- the phases do not mix: at the end (0.12 ms) no air particle is below the initial surface and
  in no column of width dx does water sit above air;
- (axisymmetric, volume interface) 2 ranks give the 1-rank state at 20 us to round-off as
  amplified by the burn and the shock.
Measured when written (2 mm, to 0.2 ms; docs/verification/free_field.md section 7): planar peak
281.7 (number) and 283.9 MPa (volume) vs 276.3 MPa open, cut-off 21.9 and 22.0 vs 22.0 us;
axisymmetric 52.1 vs 53.2 MPa, 19.0 vs 18.7 us."""
import os
import shutil
import sys

import h5py
import numpy as np

from _scenario_common import parse_arguments, read_particles, run_undex

args = parse_arguments()
DX = 2.5e-3
SURFACE = 0.2
timing = ["-sph_dx", str(DX), "-end_time", "1.2e-4", "-output_interval", "2e-5",
          "-progress_interval", "1000"]
planar = ["-scene", "free_field", "-scene_dim", "2", "-charge_radius", "0.01", "-charge_center",
          "0.15,0.05,0", "-water_box", f"0,0.3,0,{SURFACE}", "-sph_probe",
          f"0.15,{SURFACE - 0.02},0"] + timing
axisymmetric = ["-scene", "free_field", "-scene_symmetry", "axisymmetric", "-charge_radius", "0.01",
                "-charge_center", "0,0.05,0", "-water_box", f"0,0.15,0,{SURFACE}", "-sph_probe",
                f"0,{SURFACE - 0.02},0"] + timing
volume = ["-sph_density", "continuity", "-sph_interface", "volume"]
runs = {
    "number": planar + ["-air_layer", "0.05", "-water_boundary", "wall", "-sph_density", "number"],
    "volume": planar + ["-air_layer", "0.05", "-water_boundary", "wall"] + volume,
    "open": planar + ["-water_boundary", "wall,wall,wall,open", "-sph_density", "continuity"],
    "axisymmetric": axisymmetric + ["-air_layer", "0.05", "-water_boundary", "wall,open,wall,wall",
                                    "-sph_open_pressure", "101325"] + volume,
    "axisymmetric_open": axisymmetric + ["-water_boundary", "wall,open,wall,open", "-sph_density",
                                         "continuity"],
}
reference = {"number": "open", "volume": "open", "axisymmetric": "axisymmetric_open"}
figures = {}
for name, options in runs.items():
    directory = f"air_layer_{name}"
    shutil.rmtree(directory, ignore_errors=True)
    run_undex(args, 1, options + ["-output_dir", directory])
    data = np.genfromtxt(os.path.join(directory, "probes.csv"), delimiter=",", names=True)
    p, t = data["p_0"], data["time"]
    peak = int(np.argmax(p))
    cut = peak + int(np.argmax(p[peak:] < 1e6))  # the reflected tension brings p under 1 MPa
    figures[name] = {"peak": p[peak] - p[0], "cutoff": t[cut] - t[peak]}
    print(f"{name}: peak {figures[name]['peak'] / 1e6:.2f} MPa, cut-off "
          f"{1e6 * figures[name]['cutoff']:.1f} us after the peak")

ok = True
for name in reference:
    with h5py.File(f"air_layer_{name}/fields.h5", "r") as fields:
        frames = sorted(fields["particles"].keys())
        early = fields["particles"][frames[1]]  # 20 us
        air = early["material"][...] == 0
        speed = np.linalg.norm(early["velocity"][...][air], axis=1).max()
        print(f"{name}: air at 20 us: largest speed {speed:.3e} m/s")
        ok &= speed < 1e-4
        last = fields["particles"][frames[-1]]
        position, material = last["position"][...], last["material"][...]
        air, water = material == 0, material == 2
        lowest_air = position[air, 1].min()
        # In every column of width dx the water stays below the air (the surface may rise).
        column = np.floor(position[:, 0] / DX).astype(int)
        mixed = 0
        for c in np.unique(column[air]):
            in_column = column == c
            if np.any(in_column & water):
                highest_water = position[in_column & water, 1].max()
                mixed += int(highest_water > position[in_column & air, 1].min())
        print(f"{name}: end: lowest air particle at y = {lowest_air:.4f} m (surface {SURFACE} m); "
              f"columns with water above air: {mixed}")
        ok &= lowest_air > SURFACE - 1e-9 and mixed == 0
# The axisymmetric air layer (volume interface, outside pressure at the open radius) on 1 and 2
# ranks to 20 us (detonation and shock in the water): every particle's state agrees to round-off
# as amplified by the burn and the shock.
rank_runs = {}
for n_ranks in (1, 2):
    directory = f"air_layer_ranks_{n_ranks}"
    shutil.rmtree(directory, ignore_errors=True)
    short = [o if o != "1.2e-4" else "2e-5" for o in runs["axisymmetric"]]
    run_undex(args, n_ranks, short + ["-output_dir", directory])
    rank_runs[n_ranks], _, _ = read_particles(directory)
limits = {"density": 1e-11, "pressure": 1e-11, "x": 1e-12, "y": 1e-12, "vx": 1e-9, "vy": 1e-9}
for field, limit in limits.items():
    one, two = rank_runs[1][field], rank_runs[2][field]
    difference = np.max(np.abs(one - two)) / np.max(np.abs(one))
    print(f"1 vs 2 ranks at 20 us, {field}: {difference:.2e} (limit {limit:g})")
    ok &= difference < limit
for name, other in reference.items():
    peak_change = abs(figures[name]["peak"] / figures[other]["peak"] - 1.0)
    cutoff_change = abs(figures[name]["cutoff"] / figures[other]["cutoff"] - 1.0)
    print(f"{name} vs {other}: peak {100 * peak_change:.1f}%, cut-off {100 * cutoff_change:.1f}%")
    ok &= peak_change < 0.05 and cutoff_change < 0.10
sys.exit(0 if ok else 1)
