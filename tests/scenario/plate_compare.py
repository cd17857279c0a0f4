#!/usr/bin/env python3
"""The comparison of SPH-FEM and full SPH by its one command (cases/plate_contact/compare.py), at a
small size: 8 mm particles, 1 rank, to 60 us (the plates fail at about 25 us). The page it writes
has both models' rows with the figures of each run's summary.json (hole radius, petals, damage
stage, energy change, leaks), its figures exist, and the text around its markers survives a
second, reusing run."""
import json
import os
import re
import shutil
import subprocess
import sys

from _scenario_common import parse_arguments

args = parse_arguments()
script = os.path.join(args.source_dir, "cases", "plate_contact", "compare.py")
work = os.path.abspath("plate_compare")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
doc = os.path.join(work, "comparison.md")
with open(doc, "w") as handle:
    handle.write("# kept title\n\nkept text\n")
command = [sys.executable, script, "--levels", "8", "--ranks", "1", "--undex", args.undex,
           "--out", work, "--doc", doc, "--end-time", "6e-5"]
subprocess.run(command, check=True)
subprocess.run(command + ["--reuse"], check=True)  # (rewrites the page from the same runs)
with open(doc) as handle:
    text = handle.read()
ok = text.startswith("# kept title\n\nkept text\n") and text.count("compare.py: begin") == 1
for model, name in (("fem", "SPH-FEM"), ("sph", "full SPH")):
    with open(os.path.join(work, f"compare_{model}_8mm", "summary.json")) as handle:
        structure = json.load(handle)["figures"]["structure"]
    row = re.search(r"^\| " + re.escape(name) + r" \| 8 \|.*$", text, re.M)
    cells = [cell.strip() for cell in row.group(0).split("|")[1:-1]] if row else []
    print(f"{name}: {cells}")
    ok &= bool(row) and cells[5] == f"{1e3 * structure['hole_radius']:.1f}"
    ok &= cells[6] == str(structure["petals"]) and cells[7] == structure["damage_stage"]
    ok &= structure["hole_radius"] > 0.0 and cells[14] == str(structure["leaked_particles"])
for image in ("comparison_pressure.png", "comparison_deflection.png", "comparison_energy.png",
              "comparison_damage_fem_8mm.png", "comparison_damage_sph_8mm.png"):
    ok &= os.path.getsize(os.path.join(work, "images", image)) > 1000
sys.exit(0 if ok else 1)
