#!/usr/bin/env python3
"""The near-field load law case: free-field TNT explosions in the axisymmetric (r-z) form with
pressure gauges at 1.5 to 12 charge radii on the equator and on the axis, at several resolutions,
for a reference charge and a second charge of 8 times the mass (cube-root scaling doubles every
length and time), plus a 1D spherical study (r0/8 to r0/160, cheap) as a cross-check. Fits
P_m = K (W^(1/3)/R)^alpha and theta/W^(1/3) = K_theta (W^(1/3)/R)^beta by least squares within
1.5-6 and within 6-12 charge radii. Then a near-field convergence study of the 2D form in a
quarter domain (r, z from 0 to 10 r0, a symmetry plane at z = 0; gauges 1.5 to 8 r0; Riemann
products-water pairs) at 24 to 64 particles per radius: P_m and theta at each level, their
errors against an independent reference (the 1D Lagrangian code at r0/640, whose gauge histories
are computed once into the output directory), the rms difference of each gauge's history from
the reference's after the peak, the near law of the finest level. Writes fit.json and calls
plot.py.

Usage: /usr/bin/python3 cases/free_field_load/run.py [--undex PATH] [--out DIR] [--quick]
       [--near-levels 24,32,48,64] [--ranks N]
  --undex   the solver (default build/undex)
  --out     the output directory (default out/free_field_load); each run in a subdirectory
  --quick   only the coarsest resolution of the reference charge (a smoke check)
  --levels  particles per charge radius of the resolution study (default 8,12,16,24); the finest
            is the one fitted and the one the second mass runs at
  --reuse   skip a run whose summary.json exists and was made by the same options
  --near-levels  particles per radius of the near-field study ('none' skips it)
  --ranks   MPI ranks of the near-field runs
"""
import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

TNT_DENSITY = 1630.0  # kg/m^3, the solver's default TNT (JWL, Dobratz & Crawford)
REFERENCE_MASS = 1.0  # kg
SECOND_MASS = 8.0  # kg: twice the reference charge radius
GAUGES = [1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0]  # R / r0
BOX = 14.0  # water box half-size (r from 0 to 14 r0, z from -14 r0 to 14 r0), in r0
END_TIME = 5.0e-4  # s for 1 kg (scaled by W^(1/3)): the 12 r0 gauge peaks near 0.33 ms
# The near-field convergence study: a smaller domain (r and z from 0 to NEAR_BOX r0, a symmetry
# plane at z = 0, so a quarter of the r-z plane) lets the 2D form reach converged resolution at
# the gauges within 8 r0; the symmetry plane and the smaller box leave the peaks unchanged
# (r0/12: equal to the full 14 r0 box to 1e-14).
NEAR_BOX = 10.0
NEAR_GAUGES = [1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0]
NEAR_END_TIME = 3.0e-4  # s for 1 kg: the 8 r0 gauge peaks at 0.19 ms, P_m/e by 0.26 ms
NEAR_LEVELS = "24,32,48,64"
# The independent reference of these peaks: bench/verification/lagrange_sphere.py --mass 1
# --cells-per-r0 640 --gauges 1.5 2 3 4 5 6 8 10 12 --water-radius 14 --end-time 5e-4 (the same
# equations, a 1D spherical Lagrangian code; peaks within 0.8% of its own 320 cells per r0), and
# its decay times theta.
REFERENCE_PEAKS_MPA = {1.5: 3289.0, 2.0: 1639.3, 3.0: 705.6, 4.0: 420.2, 5.0: 290.8, 6.0: 219.6,
                       8.0: 148.3, 10.0: 109.45, 12.0: 85.53}
REFERENCE_DECAY_TIMES_MS = {1.5: 0.00627, 2.0: 0.01346, 3.0: 0.03269, 4.0: 0.04313, 5.0: 0.05079,
                            6.0: 0.05686, 8.0: 0.06492, 10.0: 0.07208, 12.0: 0.07848}
SPHERICAL_LEVEL = 80  # particles per radius of the 1D spherical cross-check
# The 1D spherical resolution study (cheap): the 2D levels and finer, to see where the peak
# converges and how far the axisymmetric form at the same resolution is from the 1D one.
SPHERICAL_LEVELS = [8, 12, 16, 24, 40, 80, 160]
REFLECTION_SPEED = 2100.0  # m/s, see reflection_time
NEAR = (1.5, 6.0)  # fit ranges in R / r0, both ends included
FAR = (6.0, 12.0)
UNDEX_SETTINGS = ["-sph_density", "continuity"]
EXTRA_SETTINGS = []  # --interface riemann adds -sph_interface riemann
# The near-field study treats the products-water pairs by their Riemann problem: behind the shock
# the plain pairs put the products 1.4-4.4 times above the reference's pressure where the bubble
# reaches a gauge (2-3 r0), more on the axis than on the equator; the Riemann pairs stay within
# 10-20% of it (docs/cases/free_field_load.md, "Near-field convergence").
NEAR_SETTINGS = ["-sph_interface", "riemann"]
P_COLE, ALPHA_COLE, THETA_COLE, BETA_COLE = 52.4, 1.13, 0.084, -0.23  # MPa, -, ms, -


# The reference's pressure histories at the gauges: the 1D Lagrangian code with the same
# equations at r0/640 (46 s; bench/verification/lagrange_sphere.py), written once into the output
# directory. The near-field study compares each gauge's history with it after the peak.
REFERENCE_HISTORY_ARGS = ["--mass", "1", "--cells-per-r0", "640", "--gauges", "1.5", "2", "3", "4",
                          "5", "6", "8", "10", "12", "--water-radius", "14", "--end-time", "5e-4"]
HISTORY_DELAY = 5e-6  # s after the reference's peak where the comparison starts


def reference_histories(out):
    """{R/r0: (times [s], pressure [Pa])} of the reference, from out/reference_history.csv
    (computed first when missing)."""
    path = os.path.join(out, "reference_history.csv")
    if not os.path.exists(path):
        print("run the reference histories (1D Lagrangian code, r0/640)", flush=True)
        command = [sys.executable, os.path.join(REPO, "bench", "verification",
                                                "lagrange_sphere.py")] + REFERENCE_HISTORY_ARGS
        with open(os.path.join(out, "reference_history.log"), "w") as log:
            status = subprocess.call(command + ["--out", path + ".tmp"], stdout=log,
                                     stderr=subprocess.STDOUT)
        if status != 0:
            sys.exit(f"run.py: the reference history failed (exit {status}); see "
                     f"{out}/reference_history.log")
        os.replace(path + ".tmp", path)
    with open(path) as f:
        header = f.readline().strip().split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    histories = {}
    for column, name in enumerate(header[1:], 1):
        radii = float(name[len("p_"):-len("r0_Pa")])
        histories[radii] = (table[:, 0], table[:, column])
    return histories


def history_errors(directory, gauges, reference, end_time):
    """Per gauge: the rms difference between its pressure history and the reference's from
    HISTORY_DELAY after the reference's peak to end_time, over the reference's peak overpressure."""
    data = np.genfromtxt(os.path.join(directory, "probes.csv"), delimiter=",", names=True)
    times = data["time"]
    errors = []
    for k, (_, radii) in enumerate(gauges):
        reference_times, reference_pressure = reference[radii]
        expected = np.interp(times, reference_times, reference_pressure)
        peak = int(np.argmax(expected))
        window = (times > times[peak] + HISTORY_DELAY) & (times <= end_time)
        difference = data[f"p_{k}"][window] - expected[window]
        errors.append(float(np.sqrt(np.mean(difference ** 2)) /
                            (expected[peak] - reference_pressure[0])))
    return errors


def charge_radius(mass):
    """Radius [m] of a TNT sphere of `mass` kg."""
    return (3.0 * mass / (4.0 * math.pi * TNT_DENSITY)) ** (1.0 / 3.0)


def run_spec(name, mass, level, symmetry, near=False):
    """The undex command line of one run: the charge, the lattice, the box and the gauges (near:
    the near-field study's quarter domain, gauges and end time)."""
    r0 = charge_radius(mass)
    scale = mass ** (1.0 / 3.0)
    g = lambda v: f"{v:.9g}"
    box_r0 = NEAR_BOX if near else BOX
    box = box_r0 * r0
    probes = []
    directions = []
    for f in NEAR_GAUGES if near else GAUGES:
        probes += ["-sph_probe", f"{g(f * r0)},0,0"]
        directions.append(("equator", f))
        if symmetry == "axisymmetric":
            probes += ["-sph_probe", f"0,{g(f * r0)},0"]
            directions.append(("axis", f))
    if near:
        # r = 0 is the axis (a mirror), z = 0 a symmetry plane through the charge centre.
        domain = ["-water_box", f"0,{g(box)},0,{g(box)}", "-water_boundary", "wall,open,wall,open"]
    else:
        domain = ["-water_box", f"0,{g(box)}" +
                  (f",{g(-box)},{g(box)}" if symmetry == "axisymmetric" else "")]
    end_time = (NEAR_END_TIME if near else END_TIME) * scale
    args = ["-scene", "free_field", "-scene_symmetry", symmetry, "-charge_mass", g(mass),
            "-sph_dx", g(r0 / level)] + domain + probes + UNDEX_SETTINGS + \
        (NEAR_SETTINGS if near else EXTRA_SETTINGS) + [
                "-end_time", g(end_time), "-output_interval", g(end_time),
                "-progress_interval", "30"]
    return {"name": name, "mass": mass, "level": level, "symmetry": symmetry, "r0": r0,
            "near": near, "box_r0": box_r0, "args": args, "gauges": directions}


def run(undex, out, spec, reuse, ranks=1):
    """Runs one case (or reuses it) on `ranks` MPI ranks; returns its directory."""
    directory = os.path.join(out, spec["name"])
    launcher = ["mpiexec", "-n", str(ranks), "--oversubscribe"] if ranks > 1 else []
    command = launcher + [undex] + spec["args"] + ["-output_dir", directory]
    meta_path = os.path.join(directory, "command.json")
    if reuse and os.path.exists(os.path.join(directory, "summary.json")) and os.path.exists(meta_path):
        with open(meta_path) as f:
            # The same options (the launcher, the binary's path and -output_dir may differ).
            if json.load(f).get("args") == spec["args"]:
                print(f"reuse {spec['name']}", flush=True)
                return directory
    os.makedirs(directory, exist_ok=True)
    print(f"run {spec['name']}: W = {spec['mass']} kg, r0/{spec['level']}, {spec['symmetry']}"
          f"{f', {ranks} ranks' if ranks > 1 else ''}", flush=True)
    start = time.time()
    cpu_start = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(os.path.join(directory, "log.txt"), "w") as log:
        status = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT)
    wall = time.time() - start
    cpu_end = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (cpu_end.ru_utime - cpu_start.ru_utime) + (cpu_end.ru_stime - cpu_start.ru_stime)
    if status != 0:
        sys.exit(f"run.py: {spec['name']} failed (exit {status}); see {directory}/log.txt")
    with open(meta_path, "w") as f:
        json.dump({"command": command, "args": spec["args"], "ranks": ranks, "wall_s": wall,
                   "cpu_s": cpu}, f, indent=1)
    print(f"  done in {wall:.1f} s wall, {cpu:.1f} s CPU", flush=True)
    return directory


def products_arrival(directory, n_probes):
    """Per probe: the first time the gauge density falls below 950 kg/m^3 (the low-density
    products reach its kernel support; water never gets there in the shock phase), or None."""
    data = np.genfromtxt(os.path.join(directory, "probes.csv"), delimiter=",", names=True)
    times = []
    for k in range(n_probes):
        rho = data[f"rho_{k}"]
        below = np.nonzero(np.isfinite(rho) & (rho < 950.0))[0]
        times.append(float(data["time"][below[0]]) if below.size else None)
    return times, data


def shape_factor(data, k, ambient, peak_time, theta):
    """int_{t_m}^{t_m + theta} (p - p0) dt / ((P_m - p0) theta (1 - 1/e)): 1 for an exact
    exponential decay from the peak, above 1 when the pulse decays slower at first."""
    t = data["time"]
    p = data[f"p_{k}"] - ambient
    window = (t >= peak_time) & (t <= peak_time + theta)
    if window.sum() < 3:
        return None
    peak = p[window][0]
    return float(np.trapz(p[window], t[window]) / (peak * theta * (1.0 - math.exp(-1.0))))


def reflection_time(radii, r0, box_r0):
    """When the tension wave sent back by the open far side (a free surface, box_r0 r0 from the
    centre) reaches a gauge at radii r0, after its peak [s]: the path 2 (box_r0 - radii) r0 at
    2100 m/s, a bound from below (docs/verification/free_field.md, section 5: 80 us behind a
    gauge 2 r0 from the side of a 0.5 kg charge)."""
    return 2.0 * (box_r0 - radii) * r0 / REFLECTION_SPEED


def least_squares_decay(data, k, ambient, peak_time, peak, end_time):
    """theta_ls [s] and the amplitude A / (P_m - p0) of the least-squares line through
    ln(p - p0) against t from the peak until p - p0 first falls below (P_m - p0) e^(-1.5) (or
    until end_time, the far side's reflection): the same exponential as theta, but from the whole
    decay instead of one level crossing, which the ringing behind the shock front moves by
    several per cent. None if it never falls there."""
    t = data["time"]
    p = data[f"p_{k}"] - ambient
    start = int(np.searchsorted(t, peak_time))
    below = np.nonzero((p[start:] < peak * math.exp(-1.5)) | (t[start:] > end_time))[0]
    if below.size == 0 or below[0] < 3:
        return None, None
    window = slice(start, start + int(below[0]))
    slope, intercept = np.polyfit(t[window] - peak_time, np.log(p[window]), 1)
    return float(-1.0 / slope), float(math.exp(intercept) / peak)


def collect(directory, spec):
    """The gauge figures of one run: R/r0, direction, P_m - p0 [MPa], theta [ms], scaled forms."""
    with open(os.path.join(directory, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(directory, "command.json")) as f:
        meta = json.load(f)
    scale = spec["mass"] ** (1.0 / 3.0)
    probes = summary["probes"]
    arrivals, data = products_arrival(directory, len(probes))
    gauges = []
    for k, (probe, (direction, radii)) in enumerate(zip(probes, spec["gauges"])):
        distance = math.hypot(*probe["position"])
        assert abs(distance / (radii * spec["r0"]) - 1.0) < 1e-6
        over = probe["peak_pressure"] - probe["ambient_pressure"]
        theta = probe["decay_time"]
        reflection = probe["time_of_peak"] + reflection_time(radii, spec["r0"], spec["box_r0"])
        theta_ls, amplitude = least_squares_decay(data, k, probe["ambient_pressure"],
                                                  probe["time_of_peak"], over, reflection)
        gauges.append({
            "probe": k, "direction": direction, "charge_radii": radii, "distance_m": distance,
            "scaled_distance": distance / scale,  # m/kg^(1/3)
            "peak_overpressure_mpa": over / 1e6,
            "time_of_peak_s": probe["time_of_peak"],
            "arrival_time_s": probe["arrival_time"],
            "decay_time_ms": theta * 1e3 if theta is not None else None,
            "scaled_decay_time_ms": theta * 1e3 / scale if theta is not None else None,
            "decay_time_ls_ms": theta_ls * 1e3 if theta_ls else None,
            "scaled_decay_time_ls_ms": theta_ls * 1e3 / scale if theta_ls else None,
            "decay_amplitude_ls": amplitude,
            "reflection_arrival_s": reflection,
            "decayed_before_reflection": theta is not None and
                                         probe["time_of_peak"] + theta < reflection,
            "products_arrival_s": arrivals[k],
            "products_before_decay": arrivals[k] is not None and theta is not None and
                                     arrivals[k] < probe["time_of_peak"] + theta,
            "shape_factor": shape_factor(data, k, probe["ambient_pressure"],
                                         probe["time_of_peak"], theta) if theta else None,
            "cole_peak_mpa": P_COLE * (scale / distance) ** ALPHA_COLE,
            "cole_decay_time_ms": THETA_COLE * scale * (scale / distance) ** BETA_COLE,
        })
    undecayed = [g["charge_radii"] for g in gauges if g["decay_time_ms"] is None]
    if undecayed:
        sys.exit(f"run.py: {spec['name']}: no decay to P_m/e at R/r0 = {undecayed}")
    budgets = summary["budgets"]
    return {"name": spec["name"], "mass_kg": spec["mass"], "particles_per_radius": spec["level"],
            "symmetry": spec["symmetry"], "charge_radius_m": spec["r0"],
            "dx_m": spec["r0"] / spec["level"], "particles": summary["particles"]["initial"],
            "steps": summary["steps"], "end_time_s": summary["final_time"],
            "wall_time_s": summary["wall_time_s"], "script_wall_s": meta["wall_s"], "cpu_s": meta.get("cpu_s"),
            "energy_change_relative": budgets.get("energy_change_relative"),
            "command": " ".join(["undex"] + spec["args"]), "gauges": gauges}


def power_fit(x, y):
    """Least squares log y = log K + a log x; K, a and their standard errors from the residuals
    (K's by the delta method), the rms residual of log y, and the largest relative residual."""
    lx, ly = np.log(np.asarray(x)), np.log(np.asarray(y))
    design = np.column_stack([np.ones_like(lx), lx])
    coef, _, _, _ = np.linalg.lstsq(design, ly, rcond=None)
    residual = ly - design @ coef
    n = len(ly)
    dof = max(n - 2, 1)
    s2 = float(residual @ residual) / dof
    cov = s2 * np.linalg.inv(design.T @ design)
    k = math.exp(coef[0])
    return {"K": k, "K_stderr": k * math.sqrt(cov[0, 0]), "exponent": float(coef[1]),
            "exponent_stderr": math.sqrt(cov[1, 1]), "points": n,
            "rms_log_residual": math.sqrt(float(residual @ residual) / n),
            "max_relative_residual": float(np.max(np.abs(np.expm1(residual))))}


def fit_run(result, directions=("equator", "axis"), far=FAR):
    """The near and far fits of P_m and theta/W^(1/3) of one run (both directions pooled); `far`
    is the far range in R/r0 (the near-field study's gauges end at 8 r0)."""
    fits = {}
    for label, (low, high) in (("near", NEAR), ("far", far)):
        chosen = [g for g in result["gauges"] if low <= g["charge_radii"] <= high and
                  g["direction"] in directions]
        z = [1.0 / g["scaled_distance"] for g in chosen]  # W^(1/3)/R [kg^(1/3)/m]
        fits[label] = {
            "range_charge_radii": [low, high],
            "peak": power_fit(z, [g["peak_overpressure_mpa"] for g in chosen]),
            "decay_time": power_fit(z, [g["scaled_decay_time_ms"] for g in chosen]),
        }
        if all(g["scaled_decay_time_ls_ms"] for g in chosen):
            fits[label]["decay_time_ls"] = power_fit(
                z, [g["scaled_decay_time_ls_ms"] for g in chosen])
    return fits


def near_study(results, history_errors_by_level):
    """The near-field convergence study: at every gauge, P_m and theta at each level, the change
    between the two finest levels, the finest level's errors against the reference, and each
    level's history error against the reference's (history_errors_by_level[level][gauge]); the
    near law fitted to the finest level and to the reference's peaks."""
    rows = []
    for k, gauge in enumerate(results[-1]["gauges"]):
        peaks = [r["gauges"][k]["peak_overpressure_mpa"] for r in results]
        thetas = [r["gauges"][k]["decay_time_ms"] for r in results]
        reference = REFERENCE_PEAKS_MPA[gauge["charge_radii"]]
        reference_theta = REFERENCE_DECAY_TIMES_MS[gauge["charge_radii"]]
        rows.append({
            "direction": gauge["direction"], "charge_radii": gauge["charge_radii"],
            "peaks_mpa": peaks, "decay_times_ms": thetas,
            "decay_times_ls_ms": [r["gauges"][k]["decay_time_ls_ms"] for r in results],
            "finest_change": peaks[-1] / peaks[-2] - 1.0,
            "finest_decay_time_change": thetas[-1] / thetas[-2] - 1.0,
            "reference_mpa": reference, "reference_decay_time_ms": reference_theta,
            "finest_error": peaks[-1] / reference - 1.0,
            "finest_decay_time_error": thetas[-1] / reference_theta - 1.0,
            "history_errors": [errors[k] for errors in history_errors_by_level],
        })
    finest = results[-1]
    # The reference has one value per radius: its fit takes each radius once.
    chosen = [g for g in finest["gauges"] if NEAR[0] <= g["charge_radii"] <= NEAR[1] and
              g["direction"] == "equator"]
    z = [1.0 / g["scaled_distance"] for g in chosen]
    return {"levels": [r["particles_per_radius"] for r in results],
            "box_charge_radii": NEAR_BOX, "end_time_s": NEAR_END_TIME, "gauges": rows,
            "runs": results, "fit": fit_run(finest, far=(FAR[0], max(NEAR_GAUGES))),
            "fit_reference": power_fit(z, [REFERENCE_PEAKS_MPA[g["charge_radii"]]
                                           for g in chosen]),
            "fit_reference_decay_time": power_fit(
                z, [REFERENCE_DECAY_TIMES_MS[g["charge_radii"]] / REFERENCE_MASS ** (1.0 / 3.0)
                    for g in chosen])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--undex", default=os.path.join(REPO, "build", "undex"))
    parser.add_argument("--out", default=os.path.join(REPO, "out", "free_field_load"))
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--levels", default="8,12,16,24")
    parser.add_argument("--reuse", action="store_true")
    parser.add_argument("--near-levels", default=NEAR_LEVELS,
                        help="particles per radius of the near-field convergence study (quarter "
                             "domain of 10 r0, gauges to 8 r0, 0.3 ms, Riemann interface); "
                             "'none' skips it")
    parser.add_argument("--ranks", type=int, default=1,
                        help="MPI ranks of the near-field study's runs (mpiexec -n)")
    parser.add_argument("--interface", choices=["none", "riemann"], default="none",
                        help="-sph_interface of every run (riemann: the figures go to --out "
                             "only, not to docs/images)")
    options = parser.parse_args()
    EXTRA_SETTINGS.extend(["-sph_interface", options.interface])
    undex = os.path.abspath(options.undex)
    out = os.path.abspath(options.out)
    if not os.access(undex, os.X_OK):
        sys.exit(f"run.py: --undex {undex} is not an executable")
    levels = sorted(int(v) for v in options.levels.split(","))
    if options.quick:
        levels = levels[:1]
    finest = levels[-1]
    specs = [run_spec(f"w1_r{n}", REFERENCE_MASS, n, "axisymmetric") for n in levels]
    if not options.quick:
        specs.append(run_spec(f"w8_r{finest}", SECOND_MASS, finest, "axisymmetric"))
        for n in sorted(set(SPHERICAL_LEVELS + [SPHERICAL_LEVEL])):
            specs.append(run_spec(f"w1_spherical_r{n}", REFERENCE_MASS, n, "spherical"))
    near_levels = [] if options.quick or options.near_levels == "none" else \
        sorted(int(v) for v in options.near_levels.split(","))
    near_specs = [run_spec(f"near_w1_r{n}", REFERENCE_MASS, n, "axisymmetric", near=True)
                  for n in near_levels]
    os.makedirs(out, exist_ok=True)
    results = []
    near_results = []
    for spec in specs + near_specs:
        directory = run(undex, out, spec, options.reuse, options.ranks if spec["near"] else 1)
        (near_results if spec["near"] else results).append(collect(directory, spec))
        # The solver's charge radius must be the one the gauges were placed with.
        with open(os.path.join(directory, "summary.json")) as f:
            cole = json.load(f)["figures"]["cole"][0]
        assert abs(cole["distance"] / cole["charge_radii"] / spec["r0"] - 1.0) < 1e-6

    by_name = {r["name"]: r for r in results}
    reference = by_name[f"w1_r{finest}"]
    report = {
        "reference_mass_kg": REFERENCE_MASS,
        "charge_radius_m": charge_radius(REFERENCE_MASS),
        "levels": levels, "fitted_level": finest,
        "law": "P_m - p0 [MPa] = K (W^(1/3)/R)^alpha, theta/W^(1/3) [ms/kg^(1/3)] = "
               "K_theta (W^(1/3)/R)^beta; W in kg, R in m",
        "cole": {"K": P_COLE, "alpha": ALPHA_COLE, "K_theta": THETA_COLE, "beta": BETA_COLE},
        "fit": fit_run(reference),
        "fit_equator_only": fit_run(reference, ("equator",)),
        "fit_axis_only": fit_run(reference, ("axis",)),
        "runs": results,
    }
    # Resolution study: the change between the two finest levels at each gauge.
    if len(levels) >= 2:
        fine, coarse = by_name[f"w1_r{levels[-1]}"], by_name[f"w1_r{levels[-2]}"]
        report["resolution_change"] = [{
            "direction": a["direction"], "charge_radii": a["charge_radii"],
            "peak_change": a["peak_overpressure_mpa"] / b["peak_overpressure_mpa"] - 1.0,
            "decay_time_change": a["decay_time_ms"] / b["decay_time_ms"] - 1.0,
        } for a, b in zip(fine["gauges"], coarse["gauges"])]
    second = by_name.get(f"w8_r{finest}")
    if second:
        report["fit_second_mass"] = fit_run(second)
        report["similarity"] = [{
            "direction": a["direction"], "charge_radii": a["charge_radii"],
            "peak_1kg_mpa": a["peak_overpressure_mpa"], "peak_8kg_mpa": b["peak_overpressure_mpa"],
            "peak_difference": b["peak_overpressure_mpa"] / a["peak_overpressure_mpa"] - 1.0,
            "scaled_theta_1kg_ms": a["scaled_decay_time_ms"],
            "scaled_theta_8kg_ms": b["scaled_decay_time_ms"],
            "theta_difference": b["scaled_decay_time_ms"] / a["scaled_decay_time_ms"] - 1.0,
        } for a, b in zip(reference["gauges"], second["gauges"])]
    spherical = by_name.get(f"w1_spherical_r{SPHERICAL_LEVEL}")
    if spherical:
        report["fit_spherical"] = fit_run(spherical, ("equator",))
    finest_spherical = by_name.get(f"w1_spherical_r{max(SPHERICAL_LEVELS)}")
    if finest_spherical:
        report["fit_spherical_finest"] = fit_run(finest_spherical, ("equator",))
    if len(near_results) >= 2:
        reference = reference_histories(out)
        errors = [history_errors(os.path.join(out, spec["name"]), spec["gauges"], reference,
                                 NEAR_END_TIME) for spec in near_specs]
        report["near_field"] = near_study(near_results, errors)
    with open(os.path.join(out, "fit.json"), "w") as f:
        json.dump(report, f, indent=1)
    for label in ("near", "far"):
        fit = report["fit"][label]
        print(f"{label} {fit['range_charge_radii']}: P_m = {fit['peak']['K']:.4g} "
              f"(+-{fit['peak']['K_stderr']:.2g}) (W^1/3/R)^{fit['peak']['exponent']:.4f} "
              f"(+-{fit['peak']['exponent_stderr']:.2g}) MPa; theta/W^1/3 = "
              f"{fit['decay_time']['K']:.4g} (+-{fit['decay_time']['K_stderr']:.2g}) "
              f"(W^1/3/R)^{fit['decay_time']['exponent']:.4f} "
              f"(+-{fit['decay_time']['exponent_stderr']:.2g}) ms", flush=True)
    if "near_field" in report:
        fit = report["near_field"]["fit"]["near"]["peak"]
        print(f"near field, r0/{near_levels[-1]}: P_m = {fit['K']:.4g} (+-{fit['K_stderr']:.2g}) "
              f"(W^1/3/R)^{fit['exponent']:.4f} (+-{fit['exponent_stderr']:.2g}) MPa", flush=True)
        for row in report["near_field"]["gauges"]:
            print(f"  {row['direction']:7s} {row['charge_radii']:4g} r0: P_m "
                  f"{row['peaks_mpa'][-1]:8.1f} MPa, {100 * row['finest_error']:+.1f}% of the "
                  f"reference ({100 * row['finest_change']:+.1f}% from the next coarser level); "
                  f"theta {100 * row['finest_decay_time_error']:+.1f}%; history rms after "
                  f"the peak {row['history_errors'][-1]:.3f} of P_m", flush=True)
    print(f"wrote {os.path.join(out, 'fit.json')}", flush=True)
    to_docs = not options.quick and options.interface == "none"
    subprocess.check_call([sys.executable, os.path.join(HERE, "plot.py"), out] +
                          (["--docs"] if to_docs else []))


if __name__ == "__main__":
    main()
