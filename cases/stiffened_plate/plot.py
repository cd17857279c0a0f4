#!/usr/bin/env python3
"""Pictures of coupled runs on a Gmsh structure with wetted and dry parts (cases/stiffened_plate,
cases/ship_section), from each run's structure.csv, summary.json and fields.h5:

  centre_deflection.png  the centre's (charge axis') deflection to the first erosion, every run;
  structure_damage.png   the structure at the last frame, mirrored across the quarter model's
                         symmetry planes x = 0 and y = 0, coloured by damage, eroded cells left
                         out (the SPH shell: its particles, the failed ones left out);
  plate_hole.png         the wetted plate seen from the water at the last frame: damage and the
                         hole (the eroded cells, or the failed particles);
  deflection_profiles.png  the wetted plate's deflection along y = 0 and x = 0 at the last
                         frame, every FEM run (in the first directory).

    /usr/bin/python3 cases/stiffened_plate/plot.py DIR [DIR...] [--wetted-z Z]

--cut-z Z leaves out the cells above Z (a cut-away: the ship section's deck and upper side),
--elevation the view's angle (negative: from below, the water's side).
--wetted-z: the height of the wetted plate's mid-surface (default 0.0015 m, the 3 mm plate; the
ship section's 4 mm bottom: 0.002); cells with every corner within 1 mm of it make the plate."""
import argparse
import json
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def summary(directory):
    with open(os.path.join(directory, "summary.json")) as handle:
        return json.load(handle)


def last_frame(fields):
    frames = sorted(fields["shell"].keys(), key=lambda name: float(fields["shell"][name].attrs["time"]))
    return fields["shell"][frames[0]], fields["shell"][frames[-1]]


def cells_of(first, group):
    """Corners (n, 4, 3) now and at the start, damage and removed flags of the FEM shell's cells,
    or None for the SPH shell (particles, no cells)."""
    if "eroded" not in group:
        return None
    corners = group["coordinates"][...].reshape(-1, 4, 3)
    reference = first["coordinates"][...].reshape(-1, 4, 3)
    return corners, reference, np.minimum(group["damage"][...], 1.0), group["eroded"][...] > 0.5


def deflection_history(directories):
    figure, axes = plt.subplots(figsize=(6, 4))
    for directory in directories:
        history = np.genfromtxt(os.path.join(directory, "structure.csv"), delimiter=",",
                                names=True)
        first = summary(directory)["figures"]["structure"].get("first_erosion_time")
        before = history["time"] <= (first if first is not None else np.inf)
        axes.plot(1e3 * history["time"][before], 1e3 * history["monitor_uz"][before],
                  label=os.path.basename(os.path.normpath(directory)))
    axes.set_xlabel("time [ms]")
    axes.set_ylabel("centre deflection, to the first erosion [mm]")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    path = os.path.join(directories[0], "centre_deflection.png")
    figure.savefig(path, dpi=120)
    print("wrote", path)


def deflection_profiles(directories, wetted_z):
    """The wetted plate's deflection at the last frame along its symmetry lines y = 0 and x = 0
    (the FEM shell's nodes there), every run, with the eroded cells' nodes left out."""
    figure, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for directory in directories:
        with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
            first, group = last_frame(fields)
            cells = cells_of(first, group)
        if cells is None:
            continue
        corners, reference, _, eroded = cells
        plate = np.all(np.abs(reference[:, :, 2] - wetted_z) < 1e-3, axis=1) & ~eroded
        points, now = reference[plate].reshape(-1, 3), corners[plate].reshape(-1, 3)
        for index, (along, across) in enumerate(((0, 1), (1, 0))):
            on_line = np.abs(points[:, across]) < 1e-6
            order = np.argsort(points[on_line, along])
            axes[index].plot(1e3 * points[on_line, along][order],
                             1e3 * (now - points)[on_line, 2][order], ".",
                             markersize=3, label=os.path.basename(os.path.normpath(directory)))
    for index, name in enumerate(("x (along y = 0)", "y (along x = 0)")):
        axes[index].set_xlabel(f"{name} [mm]")
        axes[index].grid(alpha=0.3)
    axes[0].set_ylabel("deflection u_z at the last frame [mm]")
    axes[0].legend(fontsize=8)
    figure.tight_layout()
    path = os.path.join(directories[0], "deflection_profiles.png")
    figure.savefig(path, dpi=120)
    plt.close(figure)
    print("wrote", path)


def structure_picture(directory, cut_z, elevation):
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        first, group = last_frame(fields)
        time = float(group.attrs["time"])
        cells = cells_of(first, group)
        figure = plt.figure(figsize=(7, 6))
        axes = figure.add_subplot(projection="3d")
        mirrors = [np.array([sx, sy, 1.0]) for sx in (1, -1) for sy in (1, -1)]
        if cells is not None:
            corners, _, damage, eroded = cells
            polygons, colours = [], []
            shown = ~eroded & (cells[1][:, :, 2].mean(axis=1) <= cut_z)
            for mirror in mirrors:
                for cell in np.nonzero(shown)[0]:
                    polygons.append(corners[cell] * mirror)
                    colours.append(damage[cell])
            collection = Poly3DCollection(polygons, cmap="inferno", edgecolor=(0, 0, 0, 0.08),
                                          linewidth=0.2)
            collection.set_array(np.array(colours))
            collection.set_clim(0.0, 1.0)
            axes.add_collection3d(collection)
            points = corners[shown].reshape(-1, 3)
            removed = f"{int(eroded.sum())} cells eroded"
        else:
            points = group["coordinates"][...]
            damage = np.minimum(group["damage"][...], 1.0)
            keep = (damage < 1.0) & (first["coordinates"][...][:, 2] <= cut_z)
            for mirror in mirrors:
                collection = axes.scatter(*(points[keep] * mirror).T, c=damage[keep], s=1,
                                          cmap="inferno", vmin=0.0, vmax=1.0)
            removed = f"{int((~keep).sum())} particles at damage 1"
        extent = np.abs(points[:, :2]).max()
        axes.set_xlim(-extent, extent)
        axes.set_ylim(-extent, extent)
        low, high = points[:, 2].min(), points[:, 2].max()
        axes.set_zlim(low, high)
        axes.set_box_aspect((1.0, 1.0, max((high - low) / (2.0 * extent), 0.05)))
        axes.view_init(elev=elevation, azim=-60)
        axes.set_title(f"{os.path.basename(os.path.normpath(directory))}: t = {1e3 * time:.3f} "
                       f"ms, {removed}", fontsize=9)
        figure.colorbar(collection, ax=axes, shrink=0.6, label="damage D")
    path = os.path.join(directory, "structure_damage.png")
    figure.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(figure)
    print("wrote", path)


def hole_picture(directory, wetted_z):
    with h5py.File(os.path.join(directory, "fields.h5"), "r") as fields:
        first, group = last_frame(fields)
        time = float(group.attrs["time"])
        cells = cells_of(first, group)
        figure, axes = plt.subplots(figsize=(5.5, 5))
        if cells is not None:
            corners, reference, damage, eroded = cells
            plate = np.all(np.abs(reference[:, :, 2] - wetted_z) < 1e-3, axis=1)
            from matplotlib.collections import PolyCollection
            polygons, colours = [], []
            for sx in (1, -1):
                for sy in (1, -1):
                    for cell in np.nonzero(plate & ~eroded)[0]:
                        polygons.append(reference[cell, :, :2] * np.array([sx, sy]))
                        colours.append(damage[cell])
            collection = PolyCollection(polygons, cmap="inferno", edgecolor="none")
            collection.set_array(np.array(colours))
            collection.set_clim(0.0, 1.0)
            axes.add_collection(collection)
            extent = np.abs(reference[plate][:, :, :2]).max()
            removed = f"{int((plate & eroded).sum())} plate cells eroded"
        else:
            reference = first["coordinates"][...]
            damage = np.minimum(group["damage"][...], 1.0)
            plate = np.abs(reference[:, 2] - wetted_z) < 1e-3
            keep = plate & (damage < 1.0)
            for sx in (1, -1):
                for sy in (1, -1):
                    collection = axes.scatter(sx * reference[keep, 0], sy * reference[keep, 1],
                                              c=damage[keep], s=3, cmap="inferno", vmin=0.0,
                                              vmax=1.0)
            extent = np.abs(reference[plate][:, :2]).max()
            removed = f"{int((plate & (damage >= 1.0)).sum())} plate particles at damage 1"
        axes.set_xlim(-extent, extent)
        axes.set_ylim(-extent, extent)
        axes.set_aspect("equal")
        axes.set_xlabel("x [m]")
        axes.set_ylabel("y [m]")
        axes.set_title(f"wetted plate at its reference place, t = {1e3 * time:.3f} ms\n{removed}",
                       fontsize=9)
        figure.colorbar(collection, ax=axes, shrink=0.8, label="damage D")
    path = os.path.join(directory, "plate_hole.png")
    figure.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(figure)
    print("wrote", path)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("directories", nargs="+")
    parser.add_argument("--wetted-z", type=float, default=0.0015)
    parser.add_argument("--cut-z", type=float, default=np.inf,
                        help="leave out the cells whose reference centroid lies above this z")
    parser.add_argument("--elevation", type=float, default=20.0,
                        help="the view's elevation in degrees (negative: from below)")
    args = parser.parse_args()
    deflection_history(args.directories)
    deflection_profiles(args.directories, args.wetted_z)
    for directory in args.directories:
        structure_picture(directory, args.cut_z, args.elevation)
        hole_picture(directory, args.wetted_z)


if __name__ == "__main__":
    main()
