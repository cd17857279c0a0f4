#!/usr/bin/env python3
"""A coupled run killed (SIGKILL) right after a checkpoint and restarted with -restart ends exactly
as the run never interrupted, on 1 and 2 ranks: every particle field of the checkpoint (fluid and
interface particles), the shell's state (/shell), the glue's (/glue), the structure history
(structure.csv) and every frame of fields.h5, particles and shell, bit for bit. The contact case
at 8 mm to 0.1 ms, killed at 50 us: cells have eroded by then (at about 30 us), so the removed
interface particles and the eroded cells cross the restart too. The same with the SPH shell
(-cpl_structure sph, full SPH): its state (/sph_shell) instead of the shell's, its particles failed
and their cells opened before the kill (the first bonds break at about 25 us)."""
import os
import sys

import h5py

from _scenario_common import parse_arguments, run_killed_and_restarted

args = parse_arguments()
case = os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml")
options = ["-options_file", case, "-sph_dx", "0.008", "-sph_sponge_width", "0.04",
           "-shell_plate_cells", "24,24", "-end_time", "1e-4", "-output_interval", "2.5e-5",
           "-checkpoint_interval", "2.5e-5", "-progress_interval", "1000"]


def datasets(path, groups):
    """The bytes of every dataset under the given top-level groups of an HDF5 file."""
    found = {}
    with h5py.File(path, "r") as handle:
        for group in groups:
            if group in handle:
                handle[group].visititems(
                    lambda name, item, group=group: found.__setitem__(
                        f"{group}/{name}", item[...].tobytes())
                    if isinstance(item, h5py.Dataset) else None)
    return found


failures = 0
for structure, n_ranks in (("fem", 1), ("fem", 2), ("sph", 1), ("sph", 2)):
    groups = ["shell" if structure == "fem" else "sph_shell", "glue", "structure"]
    whole, killed, different = run_killed_and_restarted(
        args, n_ranks, options + ["-cpl_structure", structure],
        f"plate_restart_{structure}_np{n_ranks}")
    checkpoint_a = datasets(os.path.join(whole, "checkpoint.h5"), groups)
    checkpoint_b = datasets(os.path.join(killed, "checkpoint.h5"), groups)
    different += [name for name in checkpoint_a if checkpoint_a[name] != checkpoint_b.get(name)]
    fields_a = datasets(os.path.join(whole, "fields.h5"), ["particles", "shell"])
    fields_b = datasets(os.path.join(killed, "fields.h5"), ["particles", "shell"])
    if sorted(fields_a) != sorted(fields_b):
        different.append("fields.h5 frames")
    different += [name for name in fields_a if fields_a[name] != fields_b.get(name)]
    with open(os.path.join(whole, "structure.csv")) as a, \
            open(os.path.join(killed, "structure.csv")) as b:
        if a.read() != b.read():
            different.append("structure.csv")
    print(f"{structure}, np={n_ranks}: restarted run differs from the uninterrupted one in: "
          f"{different or 'nothing'} ({len(checkpoint_a)} structure datasets, "
          f"{len(fields_a)} field datasets compared)")
    failures += bool(different)
sys.exit(1 if failures else 0)
