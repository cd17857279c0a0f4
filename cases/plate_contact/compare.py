#!/usr/bin/env python3
"""SPH-FEM against full SPH on the contact case, side by side (docs/comparison.md).

    /usr/bin/python3 cases/plate_contact/compare.py [--levels 6,4] [--ranks 2] [--undex build/undex]
                                                    [--reuse] [--out out] [--doc docs/comparison.md]
                                                    [--end-time T]

Runs cases/plate_contact/case.yaml with -cpl_structure fem and with -cpl_structure sph at each
particle spacing (the plate's cells, or the SPH shell's particles at their vertices, about 5/6 of
the spacing, as run.py), each under /usr/bin/time for its memory, into out/compare_<model>_<dx>mm/
(--reuse skips a run whose summary.json is there). Then writes the figures into docs/images/
(comparison_*.png: the mean wall pressure, the centre deflection, the energy partition, the
plate's damage at four times of the run) and the generated part of docs/comparison.md (between its
markers; the text around them is kept): the table of hole radius, petals, damage stage, first
failure, deflections, peak wall pressure, energy balance, leakage, wall time and memory."""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import plot  # noqa: E402  (the case's own pictures)

MODELS = (("fem", "SPH-FEM"), ("sph", "full SPH"))
BEGIN, END = "<!-- compare.py: begin -->", "<!-- compare.py: end -->"
PLATE_AREA = 0.04  # the quarter model's wetted area [m^2]


def run_case(args, model, level):
    dx = 1e-3 * level
    cells = int(round(0.2 / (0.8333 * dx)))
    out = os.path.join(args.out, f"compare_{model}_{level:g}mm")
    if args.reuse and os.path.exists(os.path.join(out, "summary.json")):
        return out
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    command = ["/usr/bin/time", "-o", os.path.join(out, "time.txt"), "-f", "%M %e",
               "mpiexec", "-n", str(args.ranks), "--oversubscribe", args.undex,
               "-options_file", os.path.join(HERE, "case.yaml"), "-sph_dx", str(dx),
               "-sph_sponge_width", str(5 * dx), "-shell_plate_cells", f"{cells},{cells}",
               "-cpl_structure", model, "-output_dir", out, "-progress_interval", "60"]
    if args.end_time:
        command += ["-end_time", str(args.end_time), "-output_interval", str(args.end_time / 4)]
    print(" ".join(command), flush=True)
    subprocess.run(command, check=True)
    return out


def load(out):
    with open(os.path.join(out, "summary.json")) as handle:
        summary = json.load(handle)
    history = np.genfromtxt(os.path.join(out, "structure.csv"), delimiter=",", names=True)
    with open(os.path.join(out, "time.txt")) as handle:
        fields = handle.read().split()
    # (GNU time: the largest resident set of one process of the run, in KiB)
    memory_mib = float(fields[-2]) / 1024.0 if len(fields) >= 2 else float("nan")
    return summary, history, memory_mib


def figures(runs, levels, images):
    """The comparison's plots, one line per model and level."""
    styles = {"fem": "-", "sph": "--"}
    paths = {}
    plots = {
        "pressure": ("mean wall pressure [MPa]",
                     lambda h, s: 1e-6 * h["force_z"] / PLATE_AREA),
        "deflection": ("centre deflection [mm]", lambda h, s: 1e3 * h["monitor_uz"]),
        "energy": ("structure's share of the coupled energy [%]",
                   lambda h, s: 100.0 * h["structure_energy"] / h["energy"]),
    }
    for key, (label, value) in plots.items():
        figure, axes = plt.subplots(figsize=(6.4, 4))
        for model, name in MODELS:
            for level in levels:
                summary, history = runs[(model, level)][:2]
                y = value(history, summary)
                t = history["time"]
                if key == "deflection":
                    # the centre's deflection up to the first failure (then the centre leaves
                    # with the disc)
                    first = summary["figures"]["structure"].get("first_erosion_time")
                    keep = t <= (first if first is not None else np.inf)
                    t, y = t[keep], y[keep]
                axes.plot(1e3 * t, y, styles[model], label=f"{name}, {level:g} mm")
        axes.set_xlabel("time [ms]")
        axes.set_ylabel(label)
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
        if key == "pressure":
            axes.set_xlim(0.0, 0.1)
        figure.tight_layout()
        path = os.path.join(images, f"comparison_{key}.png")
        figure.savefig(path, dpi=110)
        plt.close(figure)
        paths[key] = path
    for model, _ in MODELS:
        for level in levels:
            out = runs[(model, level)][3]
            plot.plate_pictures(out)
            target = os.path.join(images, f"comparison_damage_{model}_{level:g}mm.png")
            shutil.copyfile(os.path.join(out, "plate_damage.png"), target)
            paths[f"damage_{model}_{level:g}"] = target
    return paths


def table(runs, levels):
    lines = ["| model | dx [mm] | structure | fluid particles | steps | hole radius [mm] | petals | "
             "stage | first failure [us] | centre defl. before [mm] | largest intact defl. [mm] | "
             "peak mean wall pressure [MPa] | impulse to 0.1 ms [Pa s] | energy change | leaked | "
             "wall [s] | memory per rank [MiB] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for level in levels:
        for model, name in MODELS:
            summary, history, memory, _ = runs[(model, level)]
            s = summary["figures"]["structure"]
            first = s.get("first_erosion_time")
            size = (f"{s['cells']} cells" if model == "fem"
                    else f"{s['particles']} particles")
            early = history["time"] <= 1e-4
            impulse = np.trapz(history["force_z"][early], history["time"][early]) / PLATE_AREA
            lines.append(
                f"| {name} | {level:g} | {size} | {summary['particles']['initial']} | "
                f"{summary['steps']} | {1e3 * s['hole_radius']:.1f} | {s['petals']} | "
                f"{s['damage_stage']} | {1e6 * first if first else float('nan'):.1f} | "
                f"{1e3 * s['centre_deflection_peak']:.1f} | "
                f"{1e3 * s['largest_intact_deflection_final']:.1f} | "
                f"{1e-6 * s['peak_wall_pressure']:.1f} | {impulse:.0f} | "
                f"{summary['budgets']['coupled']['largest_energy_change_relative']:.1e} | "
                f"{s['leaked_particles']} | {summary['wall_time_s']:.0f} | {memory:.0f} |")
    return "\n".join(lines)


def energy_table(runs, levels):
    lines = ["| model | dx [mm] | structure kinetic [J] | structure internal [J] | "
             "structure control (hourglass / modes) [J] | fluid's work on it [J] |",
             "|---|---|---|---|---|---|"]
    for level in levels:
        for model, name in MODELS:
            budget = runs[(model, level)][0]["budgets"]["structure"]
            control = budget.get("hourglass_energy", budget.get("mode_control_energy", 0.0))
            lines.append(f"| {name} | {level:g} | {4 * budget['kinetic_energy']:.0f} | "
                         f"{4 * budget['internal_energy']:.0f} | {4 * control:.1f} | "
                         f"{4 * budget['external_work']:.0f} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--levels", default="6,4", help="particle spacings in mm")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--reuse", action="store_true", help="keep runs already done")
    parser.add_argument("--doc", default=os.path.join(ROOT, "docs", "comparison.md"),
                        help="the page to write (its figures go to images/ beside it)")
    parser.add_argument("--out", default=os.path.join(ROOT, "out"),
                        help="where the runs' directories go")
    parser.add_argument("--end-time", type=float, default=0.0,
                        help="end the runs here (s; 0: the case's 0.4 ms)")
    args = parser.parse_args()
    levels = [float(value) for value in args.levels.split(",")]
    runs = {}
    for level in levels:
        for model, _ in MODELS:
            out = run_case(args, model, level)
            runs[(model, level)] = load(out) + (out,)
    images = os.path.join(os.path.dirname(os.path.abspath(args.doc)), "images")
    os.makedirs(images, exist_ok=True)
    paths = figures(runs, levels, images)
    relative = {key: os.path.relpath(path, os.path.dirname(os.path.abspath(args.doc)))
                for key, path in paths.items()}
    generated = [BEGIN, "",
                 f"Generated by `/usr/bin/python3 cases/plate_contact/compare.py --levels "
                 f"{args.levels} --ranks {args.ranks}` (the figures of the whole plate: 4 times "
                 f"the quarter model's energies).", "",
                 table(runs, levels), "", "Energy partition at 0.4 ms (whole plate):", "",
                 energy_table(runs, levels), "",
                 f"![mean wall pressure]({relative['pressure']})",
                 f"![centre deflection]({relative['deflection']})",
                 f"![energy partition]({relative['energy']})", "",
                 "Damage (D, the largest over the points; eroded cells and the SPH shell's "
                 "cells with a failed corner left out) at four times of the run (in the titles):",
                 ""]
    for level in levels:
        for model, name in MODELS:
            generated.append(f"{name}, {level:g} mm:\n\n"
                             f"![{name} {level:g} mm]({relative[f'damage_{model}_{level:g}']})\n")
    generated.append(END)
    text = ""
    if os.path.exists(args.doc):
        with open(args.doc) as handle:
            text = handle.read()
    block = "\n".join(generated)
    if BEGIN in text and END in text:
        text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: block, text,
                      flags=re.S)
    else:
        text = (text or "# SPH-FEM and full SPH on the contact case\n\n") + block + "\n"
    with open(args.doc, "w") as handle:
        handle.write(text)
    print("wrote", args.doc)


if __name__ == "__main__":
    main()
