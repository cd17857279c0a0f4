#!/usr/bin/env python3
"""Pictures of a plate_contact run (or any plate_charge run, SPH-FEM or full SPH): the deflection
history (the centre's until the first erosion, the intact plate's largest) and the deformed plate
coloured by damage at four times, mirrored to the whole plate.

    /usr/bin/python3 cases/plate_contact/plot.py out/plate_contact [more output dirs ...]

writes DIR/centre_deflection.png (all the dirs given, one curve each) and DIR/plate_damage.png for
each dir."""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def summary(directory):
    with open(os.path.join(directory, "summary.json")) as handle:
        return json.load(handle)


def particle_shell(group):
    """Whether a shell frame holds SPH shell particles (full SPH, -cpl_structure sph) rather than
    the FEM shell's cells."""
    return "eroded" not in group


def failed_particles(group):
    """The SPH shell's failed particles: damage 1 (its default failure fraction: at every point),
    every bond broken."""
    return group["damage"][...] >= 1.0


def intact_deflection(directory):
    """Per shell frame: the time and the largest deflection (along z) of the cells not eroded (the
    SPH shell: of the particles not failed)."""
    times, largest = [], []
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        frames = sorted(fields["shell"].keys())
        reference = fields["shell"][frames[0]]["coordinates"][...][:, 2]
        for name in frames:
            group = fields["shell"][name]
            lift = np.abs(group["coordinates"][...][:, 2] - reference)
            if particle_shell(group):
                intact = ~failed_particles(group)
            else:
                lift = lift.reshape(-1, 4)
                intact = group["eroded"][...] < 0.5
            times.append(float(group.attrs["time"]))
            largest.append(lift[intact].max() if intact.any() else np.nan)
    return np.array(times), np.array(largest)


def particle_cells(fields, frames):
    """The SPH shell's particles as triangles of their reference positions (a Delaunay
    triangulation of the flat plate), to draw them as a surface."""
    import matplotlib.tri as tri
    reference = fields["shell"][frames[0]]["coordinates"][...]
    return tri.Triangulation(reference[:, 0], reference[:, 1]).triangles


def deflection_history(directories):
    """The centre's deflection until the first cell erodes (after it the centre node leaves with
    the disc) and the intact plate's largest deflection at every frame."""
    figure, axes = plt.subplots(figsize=(6, 4))
    for directory in directories:
        history = np.genfromtxt(os.path.join(directory, "structure.csv"), delimiter=",",
                                names=True)
        first = summary(directory)["figures"]["structure"].get("first_erosion_time")
        label = os.path.basename(os.path.normpath(directory))
        before = history["time"] <= (first if first is not None else np.inf)
        line, = axes.plot(1e3 * history["time"][before], 1e3 * history["monitor_uz"][before],
                          label=f"{label}: centre, to the first erosion")
        times, largest = intact_deflection(directory)
        axes.plot(1e3 * times, 1e3 * largest, "--", color=line.get_color(),
                  label=f"{label}: intact plate, largest")
    axes.set_xlabel("time [ms]")
    axes.set_ylabel("deflection [mm]")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    path = os.path.join(directories[0], "centre_deflection.png")
    figure.savefig(path, dpi=120)
    print("wrote", path)


def plate_pictures(directory):
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        frames = sorted(fields["shell"].keys())
        picks = [frames[int(round(k * (len(frames) - 1) / 3))] for k in range(4)]
        figure = plt.figure(figsize=(12, 3.6))
        for index, name in enumerate(picks):
            group = fields["shell"][name]
            time = float(group.attrs["time"])
            if particle_shell(group):
                # (triangles of particles; those with a failed corner are open)
                triangles = particle_cells(fields, frames)
                positions = group["coordinates"][...]
                corners = positions[triangles]
                failed = failed_particles(group)
                eroded = failed[triangles].any(axis=1)
                damage = np.minimum(group["damage"][...], 1.0)[triangles].mean(axis=1)
                removed = f"{int(failed.sum())} particles failed"
            else:
                corners = group["coordinates"][...].reshape(-1, 4, 3)
                damage = np.minimum(group["damage"][...], 1.0)
                eroded = group["eroded"][...] > 0.5
                removed = f"{int(eroded.sum())} cells eroded"
            # Mirror the quarter across x = 0 and y = 0 (the scene's symmetry planes).
            polygons, colours = [], []
            for sx in (1, -1):
                for sy in (1, -1):
                    mirrored = corners * np.array([sx, sy, 1.0])
                    for cell in np.nonzero(~eroded)[0]:
                        polygons.append(mirrored[cell])
                        colours.append(damage[cell])
            axes = figure.add_subplot(1, 4, index + 1, projection="3d")
            collection = Poly3DCollection(polygons, cmap="inferno", edgecolor="none")
            collection.set_array(np.array(colours))
            collection.set_clim(0.0, 1.0)
            axes.add_collection3d(collection)
            extent = np.abs(corners[:, :, :2]).max()
            axes.set_xlim(-extent, extent)
            axes.set_ylim(-extent, extent)
            axes.set_zlim(-0.2 * extent, 0.8 * extent)
            axes.view_init(elev=25, azim=-60)
            axes.set_title(f"t = {1e3 * time:.3f} ms, {removed}", fontsize=9)
            axes.set_xticks([])
            axes.set_yticks([])
            axes.set_zticks([])
        figure.colorbar(collection, ax=figure.axes, shrink=0.7, label="damage D")
    path = os.path.join(directory, "plate_damage.png")
    figure.savefig(path, dpi=110, bbox_inches="tight")
    print("wrote", path)


def main():
    directories = sys.argv[1:] or ["out/plate_contact"]
    deflection_history(directories)
    for directory in directories:
        plate_pictures(directory)
        structure = summary(directory)["figures"]["structure"]
        print(f"{directory}: hole radius {structure.get('hole_radius')} m, "
              f"{structure.get('petals')} petals ({structure.get('damage_stage')}), "
              f"peak centre deflection {structure.get('centre_deflection_peak')} m")


if __name__ == "__main__":
    main()
