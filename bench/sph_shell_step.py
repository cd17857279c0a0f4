#!/usr/bin/env python3
"""The SPH shell's cost per particle and step: a clamped 200 x 200-particle plate (199 x 199 cells,
1 m, 10 mm mild steel, J2 with Cowper-Symonds, 5 stress points) given 100 m/s so that it yields,
run for a fixed number of steps on 1 and 2 ranks: docs/performance.md, "SPH shell".

    /usr/bin/python3 bench/sph_shell_step.py [--undex build/undex] [--steps 100] [--ranks 1,2]
        [--options "-sph_shell_gradient quadratic"]

From each run's summary.json: the stage `structure` (the shell's steps, the largest over the ranks)
over particles x steps, and the plastic strain reached (to show the points were plastic)."""
import argparse
import json
import os
import subprocess
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--undex", default=os.path.join(ROOT, "build", "undex"))
    parser.add_argument("--steps", type=int, default=100)
    parser.add_argument("--ranks", default="1,2")
    parser.add_argument("--cells", type=int, default=199)
    parser.add_argument("--options", default="", help="more undex options, one string")
    args = parser.parse_args()
    print("| ranks | particles | steps | structure stage [s] | µs per particle-step | "
          "time step [s] | max plastic strain |")
    print("|---|---|---|---|---|---|---|")
    for n_ranks in [int(r) for r in args.ranks.split(",")]:
        with tempfile.TemporaryDirectory() as out:
            command = ["mpiexec", "-n", str(n_ranks), "--oversubscribe", args.undex, "-scene",
                       "shell", "-cpl_structure", "sph", "-shell_plate_cells",
                       f"{args.cells},{args.cells}", "-shell_initial_velocity", "0,0,100",
                       "-max_steps", str(args.steps), "-end_time", "1", "-output_interval", "1",
                       "-output_dir", out]
            for edge in ("xmin", "xmax", "ymin", "ymax"):
                command += [f"-shell_bc_edge_{edge}", "clamped"]
            command += args.options.split()
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
            summary = json.load(open(os.path.join(out, "summary.json")))
        figures = summary["figures"]["structure"]
        particles, steps = figures["particles"], summary["steps"]
        seconds = summary["timings_s"]["structure"]
        print(f"| {n_ranks} | {particles} | {steps} | {seconds:.2f} | "
              f"{1e6 * seconds * n_ranks / (particles * steps):.2f} (x ranks) / "
              f"{1e6 * seconds / (particles * steps):.2f} (wall) | "
              f"{figures['time_step']:.3g} | {figures['max_plastic_strain']:.3g} |")


if __name__ == "__main__":
    main()
