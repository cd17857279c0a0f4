#!/usr/bin/env python3
"""The flat-plate damage study (docs/cases/plate_damage.md): how the damage of the clamped steel
plate of cases/plate_contact depends on the charge and the plate, and whether the hole follows the
load's peak pressure and the deflection its impulse.

1. Coupled SPH-FEM runs (-options_file cases/plate_contact/case.yaml, 2 ranks): charge masses x
   plate thicknesses in contact, and the grid's corners with the charge a few charge radii off;
   per run the damage stage, the hole radius against Keil's and Rajendran-Narasimhan's formulas,
   the deflections, the joint energy budget and the leaked particles.
2. The load-law surrogate (-scene shell -shell_pressure_profile charge, the FEM plate alone): the
   charge law's peak pressure scaled by `a` and its decay time by `b/a` (the impulse, peak x decay
   time, by `b`), with and without the water's radiation term: the hole at a fixed impulse with
   the peak varied, the deflection at a fixed peak with the impulse varied.

    /usr/bin/python3 cases/plate_damage/study.py                  # everything (about 1 hour)
    /usr/bin/python3 cases/plate_damage/study.py --part surrogate  # the surrogate only (minutes)
    /usr/bin/python3 cases/plate_damage/study.py --quick --no-docs --out DIR   # the test's size

Options: --undex (the binary), --ranks, --masses, --thicknesses, --standoffs (in charge radii, run
at the grid's two extremes), --part coupled|surrogate|all, --reuse (keep runs whose summary.json
exists), --no-docs (write OUT/study.json only, not the doc's tables and plots). Each run keeps
its directory under OUT (default out/plate_damage); the table goes to OUT/study.json, and,
unless --no-docs, between the markers of docs/cases/plate_damage.md and to docs/images/."""
import argparse
import importlib.util
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CASE = os.path.join(ROOT, "cases", "plate_contact", "case.yaml")
DOC = os.path.join(ROOT, "docs", "cases", "plate_damage.md")
IMAGES = os.path.join(ROOT, "docs", "images")


def load_contact_module():
    """cases/plate_contact/run.py: its hole-radius formulas and the steel's and TNT's figures, so
    that both pages compare with the same constants."""
    spec = importlib.util.spec_from_file_location(
        "plate_contact_run", os.path.join(ROOT, "cases", "plate_contact", "run.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


CONTACT = load_contact_module()
HALF_SIDE = 0.2          # m, the quarter plate's side (case.yaml's water box)
TNT_DENSITY = 1630.0     # kg/m^3, the built-in tnt
WATER_IMPEDANCE = 1000.0 * math.sqrt(2.19e9 / 1000.0)  # rho0 c0 of the built-in water [Pa s/m]
POUND = 0.45359237       # kg
INCH = 0.0254            # m
FOOT = 0.3048            # m

# The surrogate's charge law (docs/options/shell.md, defaults of -shell_charge_law_near/far and
# -shell_charge_detonation_pressure): K [MPa], alpha, K_theta [ms/kg^(1/3)], beta.
LAW_NEAR = (22.6, 1.928, 0.424, -1.57)
LAW_FAR = (45.9, 1.381, 0.0966, -0.479)
DETONATION_PRESSURE = 2.1e10  # Pa
CAP = 1.5                     # the footprint, in charge radii
REFLECTION = 2.0


def charge_radius(mass):
    return (3.0 * mass / (4.0 * math.pi * TNT_DENSITY)) ** (1.0 / 3.0)


def keil_si(mass, thickness):
    """Keil's R = 0.0704 sqrt(W/d) read with W in kg, d in m, R in m."""
    return CONTACT.keil_radius(mass, thickness)


def keil_imperial(mass, thickness):
    """Keil's R = 0.0704 sqrt(W/d) read with W in lb, d in inches and R in feet, returned in m."""
    return FOOT * 0.0704 * math.sqrt((mass / POUND) / (thickness / INCH))


def rn_radius_unit_beta(mass, thickness):
    """Rajendran-Narasimhan's R with beta = 1 [m]: R = sqrt(beta) times this."""
    return CONTACT.rajendran_narasimhan_radius(mass, thickness, 1.0)


def read_summary(directory):
    with open(os.path.join(directory, "summary.json")) as handle:
        return json.load(handle)


def run_logged(command, directory):
    os.makedirs(directory, exist_ok=True)
    start = time.monotonic()
    with open(os.path.join(directory, "log.txt"), "w") as log:
        proc = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        sys.exit(f"study: {' '.join(command)} failed ({proc.returncode}); see {directory}/log.txt")
    return time.monotonic() - start


# ---------------------------------------------------------------------------------------------
# 1. The coupled runs


def coupled_command(args, mass, thickness, standoff, directory):
    r0 = charge_radius(mass)
    # The water below the charge: as much as the case's contact charge has (0.15 m box, 50 g).
    depth = max(0.15, round(standoff + 2.0 * r0 + 0.111, 3))
    command = [args.undex, "-options_file", CASE, "-charge_mass", f"{mass:g}",
               "-shell_part_plate_thickness", f"{thickness:g}", "-charge_standoff",
               f"{standoff:.6g}", "-water_box", f"0,{HALF_SIDE:g},0,{HALF_SIDE:g},{-depth:g},0",
               "-sph_dx", f"{args.dx:g}", "-sph_sponge_width", f"{5 * args.dx:g}",
               "-shell_plate_cells", f"{args.cells},{args.cells}",
               "-end_time", f"{args.end_time:g}",
               "-output_interval", f"{args.end_time / 4:g}", "-output_dir", directory,
               "-progress_interval", "60"]
    if args.ranks > 1:
        command = [args.mpiexec, "-n", str(args.ranks), "--oversubscribe"] + command
    return command


def wall_load(directory, area):
    """The plate's mean pressure history from structure.csv (force_z over the wetted area of the
    quarter): its peak [Pa] and its time integral, the mean impulse per area [Pa s]."""
    history = np.genfromtxt(os.path.join(directory, "structure.csv"), delimiter=",", names=True)
    pressure = history["force_z"] / area
    return float(pressure.max()), float(np.trapz(pressure, history["time"]))


def coupled_run(args, mass, thickness, standoff_radii):
    r0 = charge_radius(mass)
    standoff = standoff_radii * r0
    tag = f"w{1e3 * mass:g}g_d{1e3 * thickness:g}mm_s{standoff_radii:g}"
    directory = os.path.join(args.out, "coupled", tag)
    command = coupled_command(args, mass, thickness, standoff, directory)
    if args.reuse and os.path.exists(os.path.join(directory, "summary.json")):
        wall = read_summary(directory)["wall_time_s"]
    else:
        print(" ".join(command), flush=True)
        wall = run_logged(command, directory)
    summary = read_summary(directory)
    structure = summary["figures"]["structure"]
    peak, impulse = wall_load(directory, structure["wetted_area"])
    row = {"mass": mass, "thickness": thickness, "standoff": standoff,
           "standoff_radii": standoff_radii, "charge_radius": r0,
           "stage": structure["damage_stage"], "hole_radius": structure["hole_radius"],
           "petals": structure["petals"], "eroded_cells": structure["eroded_cells"],
           "first_erosion_time": structure["first_erosion_time"],
           "centre_deflection_peak": structure["centre_deflection_peak"],
           "largest_intact_deflection_final": structure["largest_intact_deflection_final"],
           "max_plastic_strain": structure["max_plastic_strain"],
           "energy_change": summary["budgets"]["coupled"]["largest_energy_change_relative"],
           "leaked_particles": structure["leaked_particles"],
           "mean_wall_pressure_peak": peak, "mean_wall_impulse": impulse,
           "particles": summary["particles"]["initial"], "steps": summary["steps"],
           "wall_time_s": wall, "solver_wall_time_s": summary["wall_time_s"], "ranks": args.ranks,
           "keil_si": keil_si(mass, thickness), "keil_imperial": keil_imperial(mass, thickness),
           "rn_unit_beta": rn_radius_unit_beta(mass, thickness),
           "command": " ".join(command)}
    row["rn_beta"] = (row["hole_radius"] / row["rn_unit_beta"]) ** 2
    print(f"  {tag}: {row['stage']}, hole {1e3 * row['hole_radius']:.1f} mm, energy "
          f"{row['energy_change']:.1e}, leaked {row['leaked_particles']}, {wall:.0f} s", flush=True)
    return row


def coupled_study(args):
    masses = [float(value) for value in args.masses.split(",")]
    thicknesses = [float(value) for value in args.thicknesses.split(",")]
    standoffs = [float(value) for value in args.standoffs.split(",") if value]
    if args.extremes_only:
        # the plate that should barely yield (the smallest charge, the thickest plate, the
        # largest standoff) and the one that should perforate at once (the largest charge in
        # contact with the thinnest plate)
        return [coupled_run(args, min(masses), max(thicknesses), max(standoffs + [0.0])),
                coupled_run(args, max(masses), min(thicknesses), 0.0)]
    rows = [coupled_run(args, mass, thickness, 0.0) for mass in masses for thickness in thicknesses]
    corners = [(min(masses), max(thicknesses)), (max(masses), min(thicknesses))]
    seen = set()
    for standoff in standoffs:
        for mass, thickness in corners:
            if (mass, thickness, standoff) not in seen:
                seen.add((mass, thickness, standoff))
                rows.append(coupled_run(args, mass, thickness, standoff))
    return rows


def keil_fit(rows):
    """The least-squares k of R = k sqrt(W/d) (W in kg, d in m) over the contact runs with a
    hole, and the scatter of R / (k sqrt(W/d)) about 1."""
    holes = [row for row in rows if row["standoff"] == 0.0 and row["hole_radius"] > 0.0]
    if not holes:
        return None
    scale = np.array([math.sqrt(row["mass"] / row["thickness"]) for row in holes])
    radius = np.array([row["hole_radius"] for row in holes])
    k = float(np.dot(scale, radius) / np.dot(scale, scale))
    ratio = radius / (k * scale)
    # and the power n of R ~ (W/d)^n by least squares in log-log (Keil's: 1/2)
    power = float(np.polyfit(np.log(scale ** 2), np.log(radius), 1)[0]) if len(holes) > 1 else None
    return {"k": k, "power": power, "runs": len(holes), "ratio_min": float(ratio.min()),
            "ratio_max": float(ratio.max()),
            "keil_si_over_fit": 0.0704 / k,
            "keil_imperial_over_fit": keil_imperial(1.0, 1.0) / k}


# ---------------------------------------------------------------------------------------------
# 2. The load-law surrogate


def footprint_load(mass, peak_factor, impulse_factor):
    """The load on the axis (inside the footprint, the detonation pressure scaled by a): its peak
    [Pa], decay time [s] and impulse [Pa s]; and the reflected law's at 2 r0 from the charge
    centre."""
    scale = mass ** (1.0 / 3.0)
    r0 = charge_radius(mass)
    theta_cap = 1e-3 * scale * LAW_NEAR[2] * (scale / (CAP * r0)) ** LAW_NEAR[3]
    theta_cap *= impulse_factor / peak_factor
    peak = peak_factor * DETONATION_PRESSURE
    r2 = 2.0 * r0
    peak_2 = REFLECTION * peak_factor * 1e6 * LAW_NEAR[0] * (scale / r2) ** LAW_NEAR[1]
    theta_2 = (impulse_factor / peak_factor) * 1e-3 * scale * LAW_NEAR[2] * \
        (scale / r2) ** LAW_NEAR[3]
    return {"peak": peak, "theta": theta_cap, "impulse": peak * theta_cap,
            "peak_2r0": peak_2, "impulse_2r0": peak_2 * theta_2}


def surrogate_command(args, mass, thickness, peak_factor, impulse_factor, impedance, directory):
    r0 = charge_radius(mass)
    near = (LAW_NEAR[0] * peak_factor, LAW_NEAR[1], LAW_NEAR[2] * impulse_factor / peak_factor,
            LAW_NEAR[3])
    far = (LAW_FAR[0] * peak_factor, LAW_FAR[1], LAW_FAR[2] * impulse_factor / peak_factor,
           LAW_FAR[3])
    load = footprint_load(mass, peak_factor, impulse_factor)
    # The pulse resolved by 6 steps at least (the load is sampled at the steps).
    dt = min(5e-7, load["theta"] / 6.0)
    return [args.undex, "-scene", "shell", "-shell_plate_size", f"{HALF_SIDE},{HALF_SIDE}",
            "-shell_plate_cells", f"{args.surrogate_cells},{args.surrogate_cells}",
            "-shell_part_plate_thickness", f"{thickness:g}", "-shell_part_plate_material", "steel",
            "-shell_bc_edge_xmin", "symmetry", "-shell_bc_edge_ymin", "symmetry",
            "-shell_bc_edge_xmax", "clamped", "-shell_bc_edge_ymax", "clamped",
            # the deflection half-way from the axis to the clamped edge, clear of the hole
            "-shell_monitor_point", f"{0.5 * HALF_SIDE:g},0,0",
            "-shell_pressure_profile", "charge", "-shell_charge_mass", f"{mass:g}",
            "-shell_charge_centre", f"0,0,{-(r0 + 0.5 * thickness):.6e}",
            "-shell_charge_footprint", "detonation",
            "-shell_charge_detonation_pressure", f"{DETONATION_PRESSURE * peak_factor:.6g}",
            "-shell_charge_law_near", ",".join(f"{value:.6g}" for value in near),
            "-shell_charge_law_far", ",".join(f"{value:.6g}" for value in far),
            "-shell_pressure_impedance", f"{impedance:.6g}", "-fem_dt", f"{dt:.6g}",
            "-end_time", f"{args.surrogate_end_time:g}",
            "-output_interval", f"{args.surrogate_end_time / 5:g}", "-output_dir", directory]


def surrogate_run(args, family, mass, thickness, peak_factor, impulse_factor, impedance):
    tag = f"{family}_a{peak_factor:g}_b{impulse_factor:g}"
    directory = os.path.join(args.out, "surrogate", tag)
    command = surrogate_command(args, mass, thickness, peak_factor, impulse_factor, impedance,
                                directory)
    if args.reuse and os.path.exists(os.path.join(directory, "summary.json")):
        wall = read_summary(directory)["wall_time_s"]
    else:
        wall = run_logged(command, directory)
    summary = read_summary(directory)
    structure = summary["figures"]["structure"]
    cells = args.surrogate_cells
    cell_size = HALF_SIDE / cells
    central = edge = 0
    for record in structure["eroded"]:
        x, y = record["centroid"][0], record["centroid"][1]
        if max(x, y) > HALF_SIDE - 2.0 * cell_size:
            edge += 1  # torn at the clamped edges
        else:
            central += 1
    budget = summary["budgets"]["structure"]
    stored = budget["kinetic_energy"] + budget["internal_energy"] + budget["hourglass_energy"]
    times = [record["time"] for record in structure["eroded"]]
    row = {"family": family, "mass": mass, "thickness": thickness, "peak_factor": peak_factor,
           "impulse_factor": impulse_factor, "impedance": impedance,
           "central_eroded_cells": central, "edge_eroded_cells": edge,
           # the whole plate's central hole: four quarters
           "hole_radius": math.sqrt(4.0 * central * cell_size ** 2 / math.pi),
           "first_erosion_time": min(times) if times else None,
           "half_span_deflection_peak": structure["centre_deflection_peak"],
           "max_plastic_strain": structure["max_plastic_strain"],
           "energy_residual": abs(stored - budget["external_work"]) / budget["external_work"],
           "external_work": budget["external_work"], "steps": summary["steps"],
           "wall_time_s": wall, "command": " ".join(command)}
    row.update(footprint_load(mass, peak_factor, impulse_factor))
    print(f"  {tag}: peak {row['peak'] / 1e9:.3g} GPa, impulse {row['impulse'] / 1e3:.3g} kPa s: "
          f"hole {1e3 * row['hole_radius']:.1f} mm, edge cells {edge}, half-span deflection "
          f"{1e3 * row['half_span_deflection_peak']:.1f} mm, {wall:.1f} s", flush=True)
    return row


def surrogate_study(args):
    """Four families on the case's plate (50 g, 3 mm): with the water's radiation term, the peak
    varied by a at the law's own impulse (b = 1) and the impulse varied by b at the law's own
    peak (a = 1); without it (the load then exactly the one prescribed), the same about
    b = args.bare_impulse (the law's full impulse on a plate with no water to push away tears it
    at the clamps)."""
    factors = [float(value) for value in args.factors.split(",")]
    mass, thickness = 0.05, 0.003
    rows = []
    for family, impedance, base in (("water", WATER_IMPEDANCE, 1.0),
                                    ("bare", 0.0, args.bare_impulse)):
        for factor in factors:
            rows.append(surrogate_run(args, family + "_peak", mass, thickness, factor, base,
                                      impedance))
        for factor in factors:
            rows.append(surrogate_run(args, family + "_impulse", mass, thickness, 1.0,
                                      base * factor, impedance))
    return rows


def log_slope(rows, x_key, y_key):
    """The slope of log(y) against log(x) by least squares over rows with y > 0 (two significant
    digits in the doc), or None with fewer than two."""
    points = [(row[x_key], row[y_key]) for row in rows if row[y_key] > 0.0]
    if y_key == "half_span_deflection_peak":
        # a plate torn at its clamps flies off: its displacement is no longer a deflection
        points = [(row[x_key], row[y_key]) for row in rows
                  if row[y_key] > 0.0 and row["edge_eroded_cells"] == 0]
    if len(points) < 2:
        return None
    x = np.log([point[0] for point in points])
    y = np.log([point[1] for point in points])
    return float(np.polyfit(x, y, 1)[0])


def surrogate_sensitivities(rows):
    out = {}
    for family in ("water", "bare"):
        peak_rows = [row for row in rows if row["family"] == family + "_peak"]
        impulse_rows = [row for row in rows if row["family"] == family + "_impulse"]
        out[family] = {
            "hole_vs_peak": log_slope(peak_rows, "peak", "hole_radius"),
            "deflection_vs_peak": log_slope(peak_rows, "peak", "half_span_deflection_peak"),
            "hole_vs_impulse": log_slope(impulse_rows, "impulse", "hole_radius"),
            "deflection_vs_impulse": log_slope(impulse_rows, "impulse",
                                               "half_span_deflection_peak")}
    return out


# ---------------------------------------------------------------------------------------------
# Tables, plots and the doc


def millimetres(value):
    return "–" if value is None else f"{1e3 * value:.1f}"


def coupled_table(rows):
    lines = ["| W [g] | d [mm] | standoff [mm] (r0) | stage | hole R [mm] | petals | Keil, SI / "
             "lb-in-ft [mm] | R–N β | centre defl. before erosion [mm] | largest intact defl. "
             "[mm] | mean wall impulse [Pa s] | energy change | leaked | steps | wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        lines.append(
            f"| {1e3 * row['mass']:g} | {1e3 * row['thickness']:g} | "
            f"{1e3 * row['standoff']:.0f} ({row['standoff_radii']:g}) | {row['stage']} | "
            f"{millimetres(row['hole_radius'])} | {row['petals']} | "
            f"{1e3 * row['keil_si']:.0f} / {1e3 * row['keil_imperial']:.1f} | "
            f"{row['rn_beta']:.4f} | {millimetres(row['centre_deflection_peak'])} | "
            f"{millimetres(row['largest_intact_deflection_final'])} | "
            f"{row['mean_wall_impulse']:.0f} | {row['energy_change']:.1e} | "
            f"{row['leaked_particles']} | {row['steps']} | {row['wall_time_s']:.0f} |")
    return "\n".join(lines)


FAMILY_LABELS = {"water": "radiation term", "bare": "prescribed"}


def family_label(family):
    """'water_peak' -> 'radiation term, peak varied' (the run directories keep the short name)."""
    load, varied = family.split("_")
    return f"{FAMILY_LABELS[load]}, {varied} varied"


def surrogate_table(rows):
    lines = ["| family | a (peak) | b (impulse) | peak on the axis [GPa] | decay time [µs] | "
             "impulse on the axis [kPa s] | at 2 r0: peak [GPa], impulse [kPa s] | central hole R "
             "[mm] | cells torn at the clamps | half-span deflection [mm] | energy residual | "
             "steps | wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        lines.append(
            f"| {family_label(row['family'])} | {row['peak_factor']:g} | "
            f"{row['impulse_factor']:g} | "
            f"{row['peak'] / 1e9:.3g} | {1e6 * row['theta']:.3g} | {row['impulse'] / 1e3:.3g} | "
            f"{row['peak_2r0'] / 1e9:.3g}, {row['impulse_2r0'] / 1e3:.3g} | "
            f"{millimetres(row['hole_radius'])} | {row['edge_eroded_cells']} | "
            f"{millimetres(row['half_span_deflection_peak'])} | {row['energy_residual']:.1e} | "
            f"{row['steps']} | {row['wall_time_s']:.1f} |")
    return "\n".join(lines)


def sensitivity_table(sensitivities):
    lines = ["| load | d ln R / d ln P (I fixed) | d ln w / d ln P (I fixed) | "
             "d ln R / d ln I (P fixed) | d ln w / d ln I (P fixed) |", "|---|---|---|---|---|"]

    def text(value):
        return "–" if value is None else f"{value:.2g}"

    for family, label in (("water", "with the water's radiation term"),
                          ("bare", "prescribed (no radiation term)")):
        values = sensitivities[family]
        lines.append(f"| {label} | {text(values['hole_vs_peak'])} | "
                     f"{text(values['deflection_vs_peak'])} | {text(values['hole_vs_impulse'])} | "
                     f"{text(values['deflection_vs_impulse'])} |")
    return "\n".join(lines)


def plot_coupled(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {"elastic": "tab:green", "bulging": "tab:blue", "discing": "tab:orange",
               "petalling": "tab:red"}
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    masses = sorted({row["mass"] for row in rows})
    thicknesses = sorted({row["thickness"] for row in rows})
    for row in rows:
        marker = "o" if row["standoff"] == 0.0 else "s"
        x = masses.index(row["mass"]) + 0.09 * row["standoff_radii"]
        y = thicknesses.index(row["thickness"])
        left.scatter(x, y, s=260, c=colours[row["stage"]], marker=marker, edgecolors="k")
        label = (f"R {1e3 * row['hole_radius']:.0f}" if row["hole_radius"] > 0 else
                 f"w {1e3 * row['centre_deflection_peak']:.0f}")
        left.annotate(label, (x, y), textcoords="offset points", xytext=(-12, -20), fontsize=8)
    for stage, colour in colours.items():
        left.scatter([], [], c=colour, s=80, label=stage, edgecolors="k")
    left.scatter([], [], c="w", marker="s", s=80, edgecolors="k",
                 label="standoff (right: 3, 6 r0)")
    left.set_xticks(range(len(masses)), [f"{1e3 * mass:g}" for mass in masses])
    left.set_yticks(range(len(thicknesses)), [f"{1e3 * value:g}" for value in thicknesses])
    left.set_xlim(-0.5, len(masses) - 0.1)
    left.set_ylim(-0.6, len(thicknesses) - 0.5)
    left.set_xlabel("charge mass W [g]")
    left.set_ylabel("plate thickness d [mm]")
    left.set_title("stage at 0.4 ms; R: hole radius, w: centre deflection [mm]", fontsize=9)
    left.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    contact = [row for row in rows if row["standoff"] == 0.0]
    scale = np.array([math.sqrt(row["mass"] / row["thickness"]) for row in contact])
    radius = np.array([row["hole_radius"] for row in contact])
    right.plot(scale, 1e3 * radius, "ko", label="SPH–FEM, contact")
    line = np.linspace(0.0, 1.1 * scale.max(), 50)
    right.plot(line, 1e3 * keil_imperial(1.0, 1.0) * line, "b--",
               label="Keil, W in lb, d in in, R in ft")
    fit = keil_fit(rows)
    if fit:
        right.plot(line, 1e3 * fit["k"] * line, "k:", label=f"fit R = {fit['k']:.4f} √(W/d)")
    for beta in (1.2e-3, 2e-3):
        right.plot(line, 1e3 * rn_radius_unit_beta(1.0, 1.0) * math.sqrt(beta) * line, "-",
                   alpha=0.6, label=f"Rajendran–Narasimhan, β = {beta:g}")
    right.set_xlabel("√(W/d) [√(kg/m)]")
    right.set_ylabel("hole radius at 0.4 ms [mm]")
    right.set_ylim(0.0, 1.3e3 * max(radius.max(), 1e-3))
    right.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def intact_deflection(row):
    """The half-span deflection [mm] of a plate not torn at its clamps (NaN, not drawn, else)."""
    return 1e3 * row["half_span_deflection_peak"] if row["edge_eroded_cells"] == 0 else math.nan


def plot_surrogate(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for family, colour in (("water", "tab:blue"), ("bare", "tab:red")):
        peak_rows = [row for row in rows if row["family"] == family + "_peak"]
        impulse_rows = [row for row in rows if row["family"] == family + "_impulse"]
        if peak_rows:
            impulse = peak_rows[0]["impulse"] / 1e3
            peaks = [row["peak"] / 1e9 for row in peak_rows]
            axes[0].plot(peaks, [1e3 * row["hole_radius"] for row in peak_rows], "o-",
                         color=colour,
                         label=f"{FAMILY_LABELS[family]}: hole R, I = {impulse:.3g} kPa s")
            axes[0].plot(peaks, [intact_deflection(row) for row in peak_rows],
                         "s--", color=colour,
                         label=f"{FAMILY_LABELS[family]}: half-span deflection")
        if impulse_rows:
            impulses = [row["impulse"] / 1e3 for row in impulse_rows]
            axes[1].plot(impulses, [1e3 * row["hole_radius"] for row in impulse_rows], "o-",
                         color=colour, label=f"{FAMILY_LABELS[family]}: hole R, P = 21 GPa")
            axes[1].plot(impulses, [intact_deflection(row) for row in impulse_rows],
                         "s--", color=colour,
                         label=f"{FAMILY_LABELS[family]}: half-span deflection")
    axes[0].set_title("deflection drawn for plates not torn at the clamps", fontsize=9)
    axes[0].set_xlabel("peak pressure on the axis [GPa] (impulse fixed)")
    axes[1].set_xlabel("impulse on the axis [kPa s] (peak fixed)")
    for axis in axes:
        axis.set_xscale("log")
        axis.set_ylabel("[mm]")
        axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def replace_block(text, name, body):
    """Replaces what lies between <!-- study:NAME --> and <!-- /study:NAME --> in the doc."""
    pattern = re.compile(rf"(<!-- study:{name} -->\n).*?(<!-- /study:{name} -->)", re.S)
    if not pattern.search(text):
        sys.exit(f"study: {DOC} has no block study:{name}")
    return pattern.sub(lambda match: match.group(1) + body + "\n" + match.group(2), text)


def write_doc(result):
    with open(DOC) as handle:
        text = handle.read()
    if result.get("coupled"):
        text = replace_block(text, "coupled", coupled_table(result["coupled"]))
        fit = result["keil_fit"]
        if fit:
            text = replace_block(
                text, "keil_fit",
                f"R = {fit['k']:.4f} √(W/d) (W in kg, d in m, R in m) over the {fit['runs']} "
                f"contact runs with a hole, each within {100 * (fit['ratio_min'] - 1):+.0f}% / "
                f"{100 * (fit['ratio_max'] - 1):+.0f}% of it; Keil's constant read in SI is "
                f"{fit['keil_si_over_fit']:.1f} times the fitted one, read in lb, inches and feet "
                f"{fit['keil_imperial_over_fit']:.2f} times. A free power, R ∝ (W/d)^n, fits n "
                f"= {fit['power']:.2f} (Keil's: 0.5).")
        plot_coupled(result["coupled"], os.path.join(IMAGES, "plate_damage_map.png"))
    if result.get("surrogate"):
        text = replace_block(text, "surrogate", surrogate_table(result["surrogate"]))
        text = replace_block(text, "sensitivity", sensitivity_table(result["sensitivities"]))
        plot_surrogate(result["surrogate"], os.path.join(IMAGES, "plate_damage_peak_impulse.png"))
    with open(DOC, "w") as handle:
        handle.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--mpiexec", default="mpiexec")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "plate_damage"))
    parser.add_argument("--part", default="all", choices=("all", "coupled", "surrogate"))
    parser.add_argument("--masses", default="0.025,0.05,0.1", help="charge masses [kg]")
    parser.add_argument("--thicknesses", default="0.002,0.004,0.008", help="plate thicknesses [m]")
    parser.add_argument("--standoffs", default="3,6",
                        help="standoffs [charge radii] run at the grid's two extremes (the "
                             "smallest charge on the thickest plate, the largest on the "
                             "thinnest)")
    parser.add_argument("--dx", type=float, default=0.006, help="particle spacing [m]")
    parser.add_argument("--cells", type=int, default=40, help="shell cells per quarter side")
    parser.add_argument("--end-time", type=float, default=4e-4)
    parser.add_argument("--factors", default="0.25,0.5,1,2,4",
                        help="the surrogate's factors a on the peak (b on the impulse)")
    parser.add_argument("--bare-impulse", type=float, default=0.375,
                        help="the impulse factor b about which the surrogate without the radiation "
                             "term is run")
    parser.add_argument("--surrogate-cells", type=int, default=40)
    parser.add_argument("--surrogate-end-time", type=float, default=1e-3)
    parser.add_argument("--quick", action="store_true",
                        help="the test's size: the two extremes only, to 60 us, 1 rank; the "
                             "surrogate at 20 x 20 cells to 0.2 ms, "
                             "factors 0.5, 1, 2")
    parser.add_argument("--extremes-only", action="store_true",
                        help="the coupled study's two extremes only (--quick sets it)")
    parser.add_argument("--reuse", action="store_true",
                        help="keep the runs whose summary.json exists")
    parser.add_argument("--no-docs", action="store_true",
                        help="write OUT/study.json only, not the doc's tables and plots")
    args = parser.parse_args()
    if args.quick:
        args.end_time, args.ranks = 6e-5, 1
        args.surrogate_cells, args.surrogate_end_time = 20, 2e-4
        args.extremes_only, args.factors, args.standoffs = True, "0.5,1,2", "3"
    os.makedirs(args.out, exist_ok=True)
    result_path = os.path.join(args.out, "study.json")
    result = {}
    if os.path.exists(result_path) and args.reuse:
        with open(result_path) as handle:
            result = json.load(handle)
    result["resolution"] = {"dx": args.dx, "cells": args.cells, "end_time": args.end_time,
                            "ranks": args.ranks, "surrogate_cells": args.surrogate_cells,
                            "surrogate_end_time": args.surrogate_end_time}
    if args.part in ("all", "coupled"):
        result["coupled"] = coupled_study(args)
        result["keil_fit"] = keil_fit(result["coupled"])
    if args.part in ("all", "surrogate"):
        result["surrogate"] = surrogate_study(args)
        result["sensitivities"] = surrogate_sensitivities(result["surrogate"])
    with open(result_path, "w") as handle:
        json.dump(result, handle, indent=1)
    if result.get("coupled"):
        print(coupled_table(result["coupled"]))
    if result.get("surrogate"):
        print(surrogate_table(result["surrogate"]))
        print(sensitivity_table(result["sensitivities"]))
    if not args.no_docs:
        write_doc(result)


if __name__ == "__main__":
    main()
