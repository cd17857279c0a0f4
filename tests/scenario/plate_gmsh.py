#!/usr/bin/env python3
"""A Gmsh plate in the coupled scene (-scene plate_charge -shell_mesh): the contact charge of
cases/plate_contact at the scenario size (8 mm particles, 24 x 24 cells, 0.1 ms, erosion off),
the plate read from a Gmsh MSH 2.2 file written here (the quarter plate on the plate's plane, its
mid-surface half the 3 mm thickness above the wetted face; curve groups xmin, xmax, ymin, ymax
held by -shell_bc_<set> as the scene holds the built-in plate's edges).

1. Cells numbered and oriented as the built-in plate's: the structure history is the built-in
   plate's to 1e-10 (the glue, the wetted side and the figures follow the mesh, not the plate's
   spec).
2. Every cell's corners reversed (normals against the plate's): the wetted side flips with them
   (the fluid stays below the plate: no particle crosses it), and the history agrees with the
   built-in plate's to 1e-3 (the elements' local frames start from another corner; measured
   4e-4).
3. The SPH shell (-cpl_structure sph, failure off) on the first mesh: its history is that of the
   SPH shell on the built-in plate to 1e-9 (measured 4.4e-12), no particle crossing.
"""
import os
import sys

import numpy as np

from _scenario_common import parse_arguments, run_case

args = parse_arguments()
case = os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml")
small = ["-options_file", case, "-sph_dx", "0.008", "-sph_sponge_width", "0.04",
         "-shell_plate_cells", "24,24", "-end_time", "1e-4", "-output_interval", "5e-5",
         "-fem_erosion_fraction", "0", "-progress_interval", "100"]
# The built-in plate's edge conditions on the mesh's curve groups: symmetry on x = 0 and y = 0
# (the normal displacement and the rotations that would tilt the plate across the plane),
# clamped on the other edges.
conditions = ["-shell_bc_xmin", "ux,ry,rz", "-shell_bc_ymin", "uy,rx,rz", "-shell_bc_xmax", "clamped",
              "-shell_bc_ymax", "clamped"]


def write_mesh(path, n=24, size=0.2, z=0.0015, reverse=False):
    node = lambda i, j: j * (n + 1) + i + 1
    nodes = [(i * size / n, j * size / n, z) for j in range(n + 1) for i in range(n + 1)]
    elements = []
    for j in range(n):
        for i in range(n):
            quad = [node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)]
            elements.append("3 2 5 5 " + " ".join(map(str, quad[::-1] if reverse else quad)))
    for k in range(n):
        elements.append(f"1 2 1 1 {node(0, k)} {node(0, k + 1)}")
        elements.append(f"1 2 2 2 {node(n, k)} {node(n, k + 1)}")
        elements.append(f"1 2 3 3 {node(k, 0)} {node(k + 1, 0)}")
        elements.append(f"1 2 4 4 {node(k, n)} {node(k + 1, n)}")
    with open(path, "w") as mesh:
        mesh.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n5\n")
        mesh.write('1 1 "xmin"\n1 2 "xmax"\n1 3 "ymin"\n1 4 "ymax"\n2 5 "plate"\n')
        mesh.write(f"$EndPhysicalNames\n$Nodes\n{len(nodes)}\n")
        for k, x in enumerate(nodes):
            mesh.write(f"{k + 1} {x[0]!r} {x[1]!r} {x[2]!r}\n")
        mesh.write(f"$EndNodes\n$Elements\n{len(elements)}\n")
        for k, element in enumerate(elements):
            mesh.write(f"{k + 1} {element}\n")
        mesh.write("$EndElements\n")


def run(name, options):
    return run_case(args, name, small + options)


def difference(history, reference):
    worst = 0.0
    for column in ("mean_velocity_z", "force_z", "monitor_uz", "momentum_z"):
        scale = max(np.max(np.abs(reference[column])), 1e-300)
        worst = max(worst, np.max(np.abs(history[column] - reference[column])) / scale)
    return worst


write_mesh(os.path.abspath("gmsh_plate.msh"))
write_mesh(os.path.abspath("gmsh_plate_reversed.msh"), reverse=True)
_, builtin = run("gmsh_builtin", [])
ok = True
for name, limit in (("gmsh_plate", 1e-10), ("gmsh_plate_reversed", 1e-3)):
    summary, history = run(name, ["-shell_mesh", os.path.abspath(name + ".msh")] + conditions)
    structure = summary["figures"]["structure"]
    worst = difference(history, builtin)
    print(f"{name}: largest relative difference from the built-in plate {worst:.1e}; "
          f"centre deflection {structure['centre_deflection_peak']:.5e} m, wetted area "
          f"{structure['wetted_area']:.6g} m^2, crossed {structure['leaked_particles']}")
    ok &= len(history) == len(builtin) and worst < limit and structure["leaked_particles"] == 0
    ok &= abs(structure["wetted_area"] - 0.04) < 1e-12
# The SPH shell (full SPH) on the same mesh: its particles at the mesh's vertices, the cells its
# wall; against the SPH shell on the built-in plate (measured 4.4e-12: the particles' tangent
# frames and order come from the mesh).
sph = ["-cpl_structure", "sph", "-sph_shell_failure_fraction", "0"]
sph_small = [option for option in small]
sph_small.remove("-fem_erosion_fraction")
sph_small.remove("0")


def run_sph(name, options):
    return run_case(args, name, sph_small + sph + options)


_, sph_builtin = run_sph("gmsh_sph_builtin", [])
summary, history = run_sph("gmsh_sph_plate",
                           ["-shell_mesh", os.path.abspath("gmsh_plate.msh")] + conditions)
worst = difference(history, sph_builtin)
print(f"SPH shell on the Gmsh plate: largest relative difference from the built-in plate "
      f"{worst:.1e}, crossed {summary['figures']['structure']['leaked_particles']}")
ok &= len(history) == len(sph_builtin) and worst < 1e-9
ok &= summary["figures"]["structure"]["leaked_particles"] == 0
sys.exit(0 if ok else 1)
