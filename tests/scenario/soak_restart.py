#!/usr/bin/env python3
"""Kill-and-restart soak: a coupled run (plate_charge, the contact case at 8 mm and 24 x 24 shell
cells) is killed with SIGKILL at random moments -- in set-up, in a step, while it writes a frame
or a checkpoint -- and each time continued with -restart from whatever checkpoint it left (from
the start where none was written yet), until it ends by itself. Its end state must equal the run
never interrupted bit for bit: every dataset of the final checkpoint (particles, /shell, /glue,
/structure), every frame of fields.h5, structure.csv and summary.json's figures. Then a full disk
(the checkpoint's temporary file on /dev/full) and an output directory that cannot be written
(immutable, chattr +i; where the file system has no such attribute, an output directory under
/proc) must each stop the run with exit 1 and one error line, and leave the last checkpoint as it
was. --kills sets how many kills (3 in the suite; docs/reliability.md gives a longer soak)."""
import argparse
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from _scenario_common import read_particles  # noqa: E402


def parse_arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--undex", required=True)
    parser.add_argument("--mpiexec", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--kills", type=int, default=3)
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--seed", type=int, default=18)
    parser.add_argument("--end-time", default="6e-5")
    return parser.parse_args()


args = parse_arguments()
case = os.path.join(args.source_dir, "cases", "plate_contact", "case.yaml")
options = ["-options_file", case, "-sph_dx", "0.008", "-sph_sponge_width", "0.04",
           "-shell_plate_cells", "24,24", "-end_time", args.end_time, "-output_interval", "1e-5",
           "-checkpoint_interval", "5e-6", "-progress_interval", "1000"]


def command(extra):
    return [args.mpiexec, "-n", str(args.ranks), "--oversubscribe", args.undex] + options + extra


def kill_session(proc):
    """SIGKILL to the run's whole session at once (mpiexec and every rank, found by session id:
    a launcher may put its ranks in process groups of their own), then reaps it."""
    members = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if os.getsid(int(entry)) == proc.pid:
                    members.append(int(entry))
            except (ProcessLookupError, PermissionError):
                pass
    for pid in members:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def run(extra, timeout=900):
    proc = subprocess.run(command(extra), capture_output=True, text=True, timeout=timeout)
    return proc.returncode, proc.stdout + proc.stderr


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


def summary_figures(directory):
    """summary.json without what differs between a run and its restart by design: wall times
    (*_seconds, timings_s, wall_time_s), the star forest's build count (per process: a restarted
    process builds it afresh), the restart directory and the options naming the output."""
    with open(os.path.join(directory, "summary.json")) as handle:
        summary = json.load(handle)

    def strip(value):
        if isinstance(value, dict):
            return {key: strip(item) for key, item in value.items()
                    if key not in ("wall_time_s", "timings_s", "restarted_from", "options",
                                   "output_dir", "star_forest_builds")
                    and not key.endswith("_seconds")}
        return value
    return json.dumps(strip(summary), sort_keys=True)


def differences(whole, soaked):
    different = []
    reference, time_a, step_a = read_particles(whole)
    restarted, time_b, step_b = read_particles(soaked)
    different += [f"particles/{name}" for name in reference
                  if reference[name].tobytes() != restarted[name].tobytes()]
    if (step_a, time_a) != (step_b, time_b):
        different.append(f"step/time ({step_a}, {time_a!r}) vs ({step_b}, {time_b!r})")
    for file_name, groups in (("checkpoint.h5", ["shell", "glue", "structure"]),
                              ("fields.h5", ["particles", "shell"])):
        a = datasets(os.path.join(whole, file_name), groups)
        b = datasets(os.path.join(soaked, file_name), groups)
        if sorted(a) != sorted(b):
            different.append(f"{file_name}: the datasets differ in name")
        different += [f"{file_name}:{name}" for name in a if a[name] != b.get(name)]
    with open(os.path.join(whole, "structure.csv")) as a, \
            open(os.path.join(soaked, "structure.csv")) as b:
        if a.read() != b.read():
            different.append("structure.csv")
    if summary_figures(whole) != summary_figures(soaked):
        different.append("summary.json figures")
    return different


def checksum(path):
    with open(path, "rb") as handle:
        return hashlib.sha256(handle.read()).hexdigest()


failures = []
whole, soaked = f"soak_np{args.ranks}_whole", f"soak_np{args.ranks}_killed"
for directory in (whole, soaked):
    shutil.rmtree(directory, ignore_errors=True)
start = time.monotonic()
code, output = run(["-output_dir", whole])
wall = time.monotonic() - start
if code != 0:
    print("the uninterrupted run failed:\n" + output[-3000:])
    sys.exit(1)

# The soak: kill at a random moment of a run's expected wall time, restart, again.
rng = random.Random(args.seed)
kills, restarts_from_checkpoint, attempts = 0, 0, 0
kill_times = []
while True:
    attempts += 1
    restart = os.path.exists(os.path.join(soaked, "checkpoint.h5"))
    restarts_from_checkpoint += restart
    extra = ["-output_dir", soaked] + (["-restart", soaked] if restart else [])
    proc = subprocess.Popen(command(extra), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    if kills < args.kills:
        # A moment of what is left of the run (from the checkpoint's time on), set-up included.
        progress = 0.0
        if restart:
            with h5py.File(os.path.join(soaked, "checkpoint.h5"), "r") as checkpoint:
                progress = float(checkpoint.attrs["time"]) / float(args.end_time)
        delay = rng.uniform(0.02, 0.95) * (1.0 - progress) * wall
        try:
            proc.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            kill_session(proc)
            kills += 1
            kill_times.append(round(delay, 2))
            continue
    else:
        proc.wait(timeout=900)
    output = proc.stdout.read()
    if proc.returncode != 0:
        failures.append(f"attempt {attempts} (restart: {restart}) exit {proc.returncode}: "
                        + output[-1500:])
    break
different = differences(whole, soaked) if not failures else ["(the last run failed)"]
print(f"np={args.ranks}: {kills} SIGKILLs (of {args.kills} asked) at {kill_times} s after a "
      f"start, the uninterrupted run taking {wall:.1f} s; "
      f"{restarts_from_checkpoint} restarts from a checkpoint, {attempts} starts; "
      f"differs from the uninterrupted run in: {different or 'nothing'}")
if different:
    failures.append("end state differs: " + ", ".join(different[:20]))


def expect_one_line(label, extra, directory):
    """Restarts from `directory`'s checkpoint with `extra`; must exit 1 with one error line and
    leave the checkpoint as it was."""
    before = checksum(os.path.join(directory, "checkpoint.h5"))
    code, output = run(["-restart", directory] + extra)
    errors = [line for line in output.splitlines() if line.startswith("undex: error:")]
    after = checksum(os.path.join(directory, "checkpoint.h5"))
    print(f"{label}: exit {code}, {errors[0] if len(errors) == 1 else errors}; checkpoint "
          f"{'kept' if before == after else 'CHANGED'}")
    if code != 1 or len(errors) != 1 or before != after or "PETSC ERROR" in output:
        failures.append(f"{label}: exit {code}, {len(errors)} error lines, checkpoint "
                        f"{'kept' if before == after else 'changed'}\n" + output[-1500:])


# A run killed after its first checkpoint is the starting point of both.
base = f"soak_np{args.ranks}_storage"
shutil.rmtree(base, ignore_errors=True)
run(["-output_dir", base, "-undex_kill_after_checkpoint", "1"])
if not os.path.exists(os.path.join(base, "checkpoint.h5")):
    print("the run meant to leave a checkpoint left none")
    sys.exit(1)

# Disk full: the next checkpoint's temporary file is /dev/full (every write: ENOSPC).
temporary = os.path.join(base, "checkpoint.h5.tmp")
if os.path.lexists(temporary):
    os.remove(temporary)
os.symlink("/dev/full", temporary)
expect_one_line("disk full at the next checkpoint", ["-output_dir", base], base)
os.remove(temporary)

# An output directory that cannot be written, not even by root: immutable.
immutable = subprocess.run(["chattr", "+i", base], capture_output=True).returncode == 0
try:
    if immutable:
        expect_one_line("immutable output directory", ["-output_dir", base], base)
    else:
        expect_one_line("output directory that cannot be created (/proc)",
                        ["-output_dir", "/proc/undex_soak_out"], base)
finally:
    if immutable:
        subprocess.run(["chattr", "-i", base])

for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures else 0)
