#!/usr/bin/python3
"""The speed-accuracy table of the free-field explosion (docs/speed-accuracy.md): 0.5 kg TNT with a
gauge at 15 charge radii, run in the 1D spherical, 2D axisymmetric and 3D (octant) forms at several
resolutions, kernels and integrators. For each run it records the peak overpressure P_m and the
decay time theta at the gauge, their errors against the finest 1D run and against Cole's law, the
number of particles and steps, the wall time and the peak resident memory.

    /usr/bin/python3 bench/speed_accuracy.py --undex build/undex --out out/speed_accuracy [--quick]

Writes speed_accuracy.json, speed_accuracy.csv and speed_accuracy.md (the markdown table) in --out.
The runs go one at a time under `nice -n 19`, each on one rank, with its peak RSS measured by
/usr/bin/time -f %M. --quick runs a subset of about two minutes: 1D r0/10-r0/40 (r0/40 is then
the reference), 2D r0/4 and r0/8, 3D r0/2, all kernel x integrator pairs at the coarsest only.
--reuse keeps the runs whose summary.json is already in --out. --box sets the water extent in
charge radii before the absorbing layer (default 16.5); --sponge the layer's width in charge radii
beyond it (default 4; 0 = none, the open sides then send the pulse back as a rarefaction).
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

CHARGE_MASS = 0.5  # kg of TNT
TNT_DENSITY = 1630.0  # kg/m^3, the built-in tnt's rho0
CHARGE_RADIUS = (3.0 * CHARGE_MASS / (4.0 * math.pi * TNT_DENSITY)) ** (1.0 / 3.0)  # 0.041837 m
GAUGE_RADII = 15.0  # gauge distance in charge radii
# Water extent in charge radii (--box). The open sides are free surfaces: they send the pulse back
# as a rarefaction, which reaches the gauge 2 (box - 15) r0 / c after the front.
DEFAULT_BOX_RADII = 16.5
# The absorbing layer beyond the box, in charge radii (--sponge; docs/theory/sph.md).
DEFAULT_SPONGE_RADII = 4.0
# Long enough for the 15 r0 gauge to decay past (P_m - p0)/e (arrival about 0.31 ms).
END_TIME = 0.45e-3
# The free-field verification's UNDEX settings (docs/verification/free_field.md).
UNDEX_SETTINGS = ["-sph_density", "continuity"]
KERNELS = ("cubic", "wendland")
INTEGRATORS = ("kdk", "pc")

# Particles per charge radius for each form; the finest 1D resolution is the reference of all
# forms (they model the same physics).
FULL_RESOLUTIONS = {"1D spherical": [10, 20, 40, 80, 160],
                    "2D axisymmetric": [4, 8, 12, 16],
                    "3D octant": [3, 4]}
QUICK_RESOLUTIONS = {"1D spherical": [10, 20, 40],
                     "2D axisymmetric": [4, 8],
                     "3D octant": [2]}


def form_options(form, box_radii, sponge_radii):
    """The geometry options of one form, the charge centred at the origin, with the absorbing
    layer (if any) beyond the box."""
    layer = ["-sph_sponge_width", f"{sponge_radii * CHARGE_RADIUS:.9g}"] if sponge_radii > 0 else []
    return layer + geometry_options(form, box_radii + sponge_radii)


def geometry_options(form, box_radii):
    box = f"{box_radii * CHARGE_RADIUS:.9g}"
    if form == "1D spherical":
        return ["-scene_symmetry", "spherical", "-water_box", f"0,{box}"]
    if form == "2D axisymmetric":
        return ["-scene_symmetry", "axisymmetric", "-water_box", f"0,{box},-{box},{box}"]
    return ["-scene_dim", "3", "-water_box", f"0,{box},0,{box},0,{box}",
            "-water_boundary", "wall,open,wall,open,wall,open"]


def run_matrix(resolutions, n_all_pairs):
    """(form, particles per r0, kernel, integrator) for every run: all kernel x integrator pairs
    at the n_all_pairs coarsest resolutions of each form (the coarsest only in 3D, for its cost),
    cubic + kdk at the finer ones."""
    matrix = []
    for form, levels in resolutions.items():
        for index, level in enumerate(levels):
            if index < (1 if form == "3D octant" else n_all_pairs):
                matrix += [(form, level, k, i) for k in KERNELS for i in INTEGRATORS]
            else:
                matrix.append((form, level, "cubic", "kdk"))
    return matrix


def run_name(form, level, kernel, integrator):
    return f"{form.split()[0]}_r0over{level}_{kernel}_{integrator}"


def run_one(undex, directory, form, level, kernel, integrator, box_radii, sponge_radii, reuse):
    """Runs one case into `directory` (unless reused); returns its summary.json and peak RSS."""
    summary_path = os.path.join(directory, "summary.json")
    rss_path = os.path.join(directory, "peak_rss_kb.txt")
    if not (reuse and os.path.exists(summary_path) and os.path.exists(rss_path)):
        shutil.rmtree(directory, ignore_errors=True)
        os.makedirs(directory)
        gauge = GAUGE_RADII * CHARGE_RADIUS
        command = (["nice", "-n", "19", "/usr/bin/time", "-f", "%M", "-o", rss_path, undex,
                    "-scene", "free_field", "-charge_mass", str(CHARGE_MASS),
                    "-sph_dx", f"{CHARGE_RADIUS / level:.9g}", "-sph_probe", f"{gauge:.9g},0,0",
                    "-end_time", str(END_TIME), "-sph_kernel", kernel, "-sph_integrator",
                    integrator, "-progress_interval", "1000000", "-output_dir", directory] +
                   form_options(form, box_radii, sponge_radii) + UNDEX_SETTINGS)
        with open(os.path.join(directory, "command.txt"), "w") as handle:
            handle.write(" ".join(command) + "\n")
        with open(os.path.join(directory, "log.txt"), "w") as log:
            completed = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT)
        if completed.returncode != 0:
            print(f"  failed with exit status {completed.returncode}; see {directory}/log.txt")
            return None, None
    with open(summary_path) as handle:
        summary = json.load(handle)
    with open(rss_path) as handle:
        peak_rss_kb = int(handle.read().split()[-1])
    return summary, peak_rss_kb


def row_of(form, level, kernel, integrator, summary, peak_rss_kb):
    probe = summary["probes"][0]
    cole = summary["figures"]["cole"][0]
    return {"form": form, "particles_per_r0": level, "dx_m": CHARGE_RADIUS / level,
            "kernel": kernel, "integrator": integrator, "ranks": summary["n_ranks"],
            "particles": summary["particles"]["initial"], "steps": summary["steps"],
            "wall_s": summary["wall_time_s"], "peak_rss_mb": peak_rss_kb / 1024.0,
            "peak_overpressure_pa": probe["peak_pressure"] - probe["ambient_pressure"],
            "decay_time_s": probe["decay_time"], "impulse_pa_s": probe["impulse"],
            "cole_peak_overpressure_pa": cole["cole_peak_pressure"],
            "cole_decay_time_s": cole["cole_decay_time"],
            "peak_error_cole": cole["peak_error"], "decay_error_cole": cole["decay_error"],
            "energy_change_relative": summary["budgets"]["energy_change_relative"]}


def relative(value, reference):
    if value is None or reference is None:
        return None
    return value / reference - 1.0


def add_reference_errors(rows, reference):
    for row in rows:
        row["peak_error_finest"] = relative(row["peak_overpressure_pa"],
                                            reference["peak_overpressure_pa"])
        row["decay_error_finest"] = relative(row["decay_time_s"], reference["decay_time_s"])


def microseconds(seconds):
    return "not decayed" if seconds is None else f"{1e6 * seconds:.1f}"


def percent(value):
    return "n/a" if value is None else f"{100.0 * value:+.1f}%"


def markdown_table(rows, reference, box_radii, sponge_radii):
    lines = [f"Water to {box_radii:g} r0 and a {sponge_radii:g} r0 absorbing layer beyond, gauge at {GAUGE_RADII:g} r0. Reference (\"finest\"): {reference['form']} r0/{reference['particles_per_r0']}, "
             f"{reference['kernel']} + {reference['integrator']}: P_m - p0 = "
             f"{reference['peak_overpressure_pa'] / 1e6:.2f} MPa, theta = "
             f"{1e6 * reference['decay_time_s']:.1f} us. Cole: P_m - p0 = "
             f"{reference['cole_peak_overpressure_pa'] / 1e6:.2f} MPa, theta = "
             f"{1e6 * reference['cole_decay_time_s']:.1f} us.", "",
             "| form | r0/dx | kernel | integrator | particles | steps | wall [s] | peak RSS [MB] "
             "| P_m - p0 [MPa] | P_m vs finest | P_m vs Cole | theta [us] | theta vs finest "
             "| theta vs Cole |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        lines.append(
            f"| {row['form']} | {row['particles_per_r0']} | {row['kernel']} | {row['integrator']} "
            f"| {row['particles']} | {row['steps']} | {row['wall_s']:.1f} | "
            f"{row['peak_rss_mb']:.0f} | {row['peak_overpressure_pa'] / 1e6:.2f} | "
            f"{percent(row['peak_error_finest'])} | {percent(row['peak_error_cole'])} | "
            f"{microseconds(row['decay_time_s'])} | "
            f"{percent(row['decay_error_finest'])} | {percent(row['decay_error_cole'])} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--undex", default="build/undex", help="the undex binary")
    parser.add_argument("--out", default="out/speed_accuracy", help="directory for the results")
    parser.add_argument("--quick", action="store_true", help="a subset of about two minutes")
    parser.add_argument("--box", type=float, default=DEFAULT_BOX_RADII,
                        help="water extent in charge radii (default %(default)s)")
    parser.add_argument("--sponge", type=float, default=DEFAULT_SPONGE_RADII,
                        help="absorbing layer beyond the box, in charge radii (default "
                        "%(default)s; 0 = none)")
    parser.add_argument("--reuse", action="store_true",
                        help="keep runs whose summary.json is already in --out")
    args = parser.parse_args()
    undex = os.path.abspath(args.undex)
    if not args.box > GAUGE_RADII:
        sys.exit(f"speed_accuracy: error: --box {args.box} must exceed the gauge's {GAUGE_RADII} "
                 "charge radii")
    if args.sponge < 0:
        sys.exit(f"speed_accuracy: error: --sponge {args.sponge} must be >= 0 (charge radii)")
    if not os.access(undex, os.X_OK):
        sys.exit(f"speed_accuracy: error: --undex {args.undex} is not an executable")
    os.makedirs(args.out, exist_ok=True)
    resolutions = QUICK_RESOLUTIONS if args.quick else FULL_RESOLUTIONS
    matrix = run_matrix(resolutions, 1 if args.quick else 2)
    rows, start = [], time.time()
    for number, (form, level, kernel, integrator) in enumerate(matrix, 1):
        name = run_name(form, level, kernel, integrator)
        print(f"[{number}/{len(matrix)}] {name}", flush=True)
        summary, peak_rss_kb = run_one(undex, os.path.join(args.out, name), form, level, kernel,
                                       integrator, args.box, args.sponge, args.reuse)
        if summary is None:
            continue
        row = row_of(form, level, kernel, integrator, summary, peak_rss_kb)
        rows.append(row)
        print(f"  {row['particles']} particles, {row['steps']} steps, {row['wall_s']:.1f} s, "
              f"{row['peak_rss_mb']:.0f} MB, P_m - p0 {row['peak_overpressure_pa'] / 1e6:.2f} MPa "
              f"(Cole {percent(row['peak_error_cole'])}), theta "
              f"{microseconds(row['decay_time_s'])} us (Cole {percent(row['decay_error_cole'])})",
              flush=True)
    finest_level = max(resolutions["1D spherical"])
    references = [row for row in rows if row["form"] == "1D spherical" and
                  row["particles_per_r0"] == finest_level and row["kernel"] == "cubic" and
                  row["integrator"] == "kdk"]
    if not references or references[0]["decay_time_s"] is None:
        sys.exit("speed_accuracy: error: the finest 1D run failed or did not decay")
    reference = references[0]
    add_reference_errors(rows, reference)
    with open(os.path.join(args.out, "speed_accuracy.json"), "w") as handle:
        json.dump({"charge_mass_kg": CHARGE_MASS, "charge_radius_m": CHARGE_RADIUS,
                   "gauge_charge_radii": GAUGE_RADII, "box_charge_radii": args.box,
                   "sponge_charge_radii": args.sponge,
                   "end_time_s": END_TIME, "settings": UNDEX_SETTINGS,
                   "reference": run_name(reference["form"], reference["particles_per_r0"],
                                         reference["kernel"], reference["integrator"]),
                   "total_wall_s": time.time() - start, "runs": rows}, handle, indent=1)
    with open(os.path.join(args.out, "speed_accuracy.csv"), "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    table = markdown_table(rows, reference, args.box, args.sponge)
    with open(os.path.join(args.out, "speed_accuracy.md"), "w") as handle:
        handle.write(table)
    print(table)
    print(f"{len(rows)} of {len(matrix)} runs in {time.time() - start:.0f} s; "
          f"results in {args.out}")
    return 0 if len(rows) == len(matrix) else 1


if __name__ == "__main__":
    sys.exit(main())
