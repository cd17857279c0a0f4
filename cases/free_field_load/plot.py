#!/usr/bin/env python3
"""Figures of the near-field load law case from the output of run.py (fit.json and each run's
probes.csv): the pressure histories at the gauges, P_m and theta/W^(1/3) against R/r0 with
Cole's law and the fits, and the near-field convergence study (histories at its finest level, P_m
against the spacing). Writes free_field_load_{histories,peak,theta,near}.png into the output
directory and, with --docs, copies them into docs/images/.
Usage: /usr/bin/python3 cases/free_field_load/plot.py [OUT_DIR] [--docs]
(default out/free_field_load)."""
import argparse
import json
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def histories(out, run):
    data = np.genfromtxt(os.path.join(out, run["name"], "probes.csv"), delimiter=",", names=True)
    return data


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out", nargs="?", default=os.path.join(REPO, "out", "free_field_load"))
    parser.add_argument("--docs", action="store_true")
    options = parser.parse_args()
    out = options.out
    with open(os.path.join(out, "fit.json")) as f:
        report = json.load(f)
    runs = {r["name"]: r for r in report["runs"]}
    levels, finest = report["levels"], report["fitted_level"]
    reference = runs[f"w1_r{finest}"]
    second = runs.get(f"w8_r{finest}")
    spherical = runs.get("w1_spherical_r80")
    # r0 / W^(1/3) [m/kg^(1/3)]: the same for every TNT sphere; turns R/r0 into W^(1/3)/R.
    r0_scaled = report["charge_radius_m"] / report["reference_mass_kg"] ** (1.0 / 3.0)
    written = []

    # 1. Pressure histories.
    panels = 3 if second else (2 if len(levels) > 1 else 1)
    figure, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.4), squeeze=False)
    axes = axes[0]
    data = histories(out, reference)
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len({g["charge_radii"] for g in reference["gauges"]})))
    radii = sorted({g["charge_radii"] for g in reference["gauges"]})
    for g in reference["gauges"]:
        colour = colours[radii.index(g["charge_radii"])]
        style = "-" if g["direction"] == "equator" else "--"
        label = f"{g['charge_radii']:g} r0" if g["direction"] == "equator" else None
        axes[0].plot(data["time"] * 1e3, (data[f"p_{g['probe']}"] - 101325.0) / 1e6, style,
                     color=colour, lw=1.0, label=label)
    axes[0].set_yscale("log")
    axes[0].set_xlabel("t [ms]")
    axes[0].set_ylabel("p - p0 [MPa]")
    axes[0].set_title(f"W = {reference['mass_kg']:g} kg, r0/{finest}: equator (solid), axis (dashed)",
                      fontsize=9)
    axes[0].legend(fontsize=7, ncol=2)
    if panels > 1:
        picks = [2.0, 6.0, 12.0]
        styles = [":", "-.", "--", "-"][-len(levels):]
        for level, style in zip(levels, styles):
            run = runs[f"w1_r{level}"]
            data = histories(out, run)
            for g in run["gauges"]:
                if g["direction"] != "equator" or g["charge_radii"] not in picks:
                    continue
                colour = colours[radii.index(g["charge_radii"])]
                axes[1].plot(data["time"] * 1e3, (data[f"p_{g['probe']}"] - 101325.0) / 1e6, style,
                             color=colour, lw=1.0,
                             label=f"{g['charge_radii']:g} r0, r0/{level}")
        axes[1].set_yscale("log")
        axes[1].set_xlabel("t [ms]")
        axes[1].set_title("resolution, equator gauges", fontsize=9)
        axes[1].legend(fontsize=7, ncol=1)
    if second:
        scale = second["mass_kg"] ** (1.0 / 3.0)
        for run, style, s in ((reference, "-", 1.0), (second, "--", scale)):
            data = histories(out, run)
            for g in run["gauges"]:
                if g["direction"] != "equator" or g["charge_radii"] not in (2.0, 6.0, 12.0):
                    continue
                colour = colours[radii.index(g["charge_radii"])]
                axes[2].plot(data["time"] * 1e3 / s, (data[f"p_{g['probe']}"] - 101325.0) / 1e6,
                             style, color=colour, lw=1.0,
                             label=f"{g['charge_radii']:g} r0, W = {run['mass_kg']:g} kg")
        axes[2].set_yscale("log")
        axes[2].set_xlabel("t / W^(1/3) [ms/kg^(1/3)]")
        axes[2].set_title(f"cube-root scaling, r0/{finest}", fontsize=9)
        axes[2].legend(fontsize=7)
    for axis in axes:
        top = max(np.nanmax(l.get_ydata()) for l in axis.get_lines())
        axis.set_ylim(5.0, 1.4 * top)
        axis.grid(alpha=0.3, which="both")
    figure.tight_layout()
    path = os.path.join(out, "free_field_load_histories.png")
    figure.savefig(path, dpi=120)
    plt.close(figure)
    written.append(path)

    # 2./3. P_m and theta/W^(1/3) against R/r0.
    line = np.geomspace(1.3, 14.0, 100)
    z_line = 1.0 / (line * r0_scaled)
    cole = report["cole"]
    quantities = [
        ("peak", "peak_overpressure_mpa", "P_m - p0 [MPa]", cole["K"] * z_line ** cole["alpha"]),
        ("theta", "scaled_decay_time_ms", "theta / W^(1/3) [ms/kg^(1/3)]",
         cole["K_theta"] * z_line ** cole["beta"]),
    ]
    for name, key, ylabel, cole_line in quantities:
        figure, axis = plt.subplots(figsize=(6.4, 4.8))
        valid = line >= 6.0
        axis.plot(line[~valid], cole_line[~valid], "k:", lw=1.0)
        axis.plot(line[valid], cole_line[valid], "k-", lw=1.0, label="Cole (1948), valid beyond ~6 r0")
        for level in levels[:-1]:
            run = runs[f"w1_r{level}"]
            x = [g["charge_radii"] for g in run["gauges"]]
            axis.plot(x, [g[key] for g in run["gauges"]], ".", color="0.6", ms=5,
                      label=f"W = 1 kg, r0/{level}" if level == levels[0] else None)
        series = [(reference, "equator", "o", "tab:blue"), (reference, "axis", "s", "tab:cyan")]
        if second:
            series += [(second, "equator", "x", "tab:red"), (second, "axis", "+", "tab:orange")]
        for run, direction, marker, colour in series:
            chosen = [g for g in run["gauges"] if g["direction"] == direction]
            axis.plot([g["charge_radii"] for g in chosen], [g[key] for g in chosen], marker,
                      color=colour, mfc="none", ms=7,
                      label=f"W = {run['mass_kg']:g} kg, r0/{finest}, {direction}")
        if spherical:
            axis.plot([g["charge_radii"] for g in spherical["gauges"]],
                      [g[key] for g in spherical["gauges"]], "^", color="tab:green", mfc="none",
                      ms=7, label=f"1D spherical, r0/{spherical['particles_per_radius']}")
        if name == "theta":
            chosen = [g for g in reference["gauges"] if g["decay_time_ls_ms"]]
            axis.plot([g["charge_radii"] for g in chosen],
                      [g["scaled_decay_time_ls_ms"] for g in chosen], "*", color="tab:gray",
                      ms=6, label=f"theta_ls (least-squares decay), W = 1 kg, r0/{finest}")
            for label in ("near", "far"):
                fit = report["fit"][label].get("decay_time_ls")
                if not fit:
                    continue
                low, high = report["fit"][label]["range_charge_radii"]
                span = np.geomspace(low, high, 30)
                axis.plot(span, fit["K"] * (1.0 / (span * r0_scaled)) ** fit["exponent"], "--",
                          color="tab:gray", lw=1.2,
                          label=f"theta_ls fit {low:g}-{high:g} r0: {fit['K']:.3g} "
                                f"(W^1/3/R)^{fit['exponent']:.3f}")
        for label, colour in (("near", "tab:purple"), ("far", "tab:brown")):
            fit = report["fit"][label]["peak" if name == "peak" else "decay_time"]
            low, high = report["fit"][label]["range_charge_radii"]
            span = np.geomspace(low, high, 30)
            axis.plot(span, fit["K"] * (1.0 / (span * r0_scaled)) ** fit["exponent"], "-",
                      color=colour, lw=1.6,
                      label=f"fit {low:g}-{high:g} r0: {fit['K']:.3g} (W^1/3/R)^{fit['exponent']:.3f}")
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("R / r0")
        axis.set_ylabel(ylabel)
        axis.set_xticks([1.5, 2, 3, 4, 6, 8, 10, 12])
        axis.set_xticklabels(["1.5", "2", "3", "4", "6", "8", "10", "12"])
        axis.grid(alpha=0.3, which="both")
        axis.legend(fontsize=7)
        axis.set_title("scaled by W^(1/3); " + ("peak overpressure" if name == "peak"
                                               else "decay time to P_m/e"), fontsize=9)
        figure.tight_layout()
        path = os.path.join(out, f"free_field_load_{name}.png")
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)

    # 4. The near-field convergence study: histories at the finest level, P_m against spacing.
    near = report.get("near_field")
    if near:
        near_runs = {r["particles_per_radius"]: r for r in near["runs"]}
        top = near_runs[near["levels"][-1]]
        figure, axes = plt.subplots(1, 2, figsize=(11.0, 4.4))
        data = histories(out, top)
        radii = sorted({g["charge_radii"] for g in top["gauges"]})
        colours = dict(zip(radii, plt.cm.viridis(np.linspace(0.0, 0.9, len(radii)))))
        for g in top["gauges"]:
            axes[0].plot(data["time"] * 1e3, (data[f"p_{g['probe']}"] - 101325.0) / 1e6,
                         "-" if g["direction"] == "equator" else "--", lw=0.9,
                         color=colours[g["charge_radii"]],
                         label=f"{g['charge_radii']:g} r0" if g["direction"] == "equator" else None)
        axes[0].set_yscale("symlog", linthresh=10.0)
        axes[0].set_xlabel("t [ms]")
        axes[0].set_ylabel("p - p0 [MPa]")
        axes[0].set_title(f"W = 1 kg, r0/{top['particles_per_radius']}: equator (solid), axis "
                          "(dashed)", fontsize=9)
        axes[0].legend(fontsize=7, ncol=2)
        axes[0].grid(alpha=0.3)
        spacing = [1.0 / n for n in near["levels"]]
        for row in near["gauges"]:
            if row["direction"] != "equator":
                continue
            colour = colours[row["charge_radii"]]
            axes[1].plot(spacing, [v / row["reference_mpa"] for v in row["peaks_mpa"]], "o-",
                         color=colour, ms=4, label=f"{row['charge_radii']:g} r0")
        axes[1].axhline(1.0, color="k", lw=0.8)
        axes[1].set_xlim(left=0.0)
        axes[1].set_xlabel("dx / r0")
        axes[1].set_ylabel("P_m / reference (1D Lagrangian, r0/640)")
        axes[1].set_title("peak against spacing, equator", fontsize=9)
        axes[1].legend(fontsize=7, ncol=2)
        axes[1].grid(alpha=0.3)
        figure.tight_layout()
        path = os.path.join(out, "free_field_load_near.png")
        figure.savefig(path, dpi=120)
        plt.close(figure)
        written.append(path)

    for path in written:
        print(f"wrote {path}")
        if options.docs:
            target = os.path.join(REPO, "docs", "images", os.path.basename(path))
            shutil.copyfile(path, target)
            print(f"copied to {target}")


if __name__ == "__main__":
    main()
