#!/usr/bin/env python3
"""Options fuzz: every option `undex -help` lists is given bad and edge values (not a number, NaN,
+-inf, 0, negative, 1e308, 1e-300, too few and too many list values, the empty string) in a small,
fast run of a scene that reads it. Each run must end with exit status 0 or 1 within a time limit,
and exit 1 with exactly one 'undex: error:' line that names the option: no signal, no hang, no
PETSc traceback, no sanitizer report. The option list comes from the program, so a new option is
covered without editing this test.

By default each option gets a deterministic share of the value classes (--classes-per-option,
rotating over the options so that every class is tried on every kind of option); --all tries every
class on every option (docs/reliability.md gives the counts and the time)."""
import argparse
import concurrent.futures
import math
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile

# Fast settings of each scene (a few steps of a small problem); the fuzzed option replaces its
# own entry here.
SCENE_BASES = {
    "shock_tube": ["-shock_tube_n_left", "20"],
    "shell": ["-shell_plate_cells", "4,4"],
    # the shell scene with the SPH shell (-scene shell -cpl_structure sph)
    "shell_sph": ["-cpl_structure", "sph", "-shell_plate_cells", "4,4"],
    "blast": ["-blast_n", "6", "-blast_dim", "2"],
    "periodic_box": ["-box_n", "4", "-box_dim", "2"],
    "free_field": ["-scene_dim", "1", "-charge_shape", "slab", "-charge_radius", "0.01",
                   "-sph_dx", "0.002"],
    "plate_wave": [],
    "plate_charge": ["-charge_mass", "0.001", "-sph_dx", "0.004", "-shell_plate_cells", "4,4",
                     "-water_box", "0,0.05,0,0.05,-0.05,0"],
}
COMMON = ["-max_steps", "3", "-progress_interval", "1000"]
# The cheapest scene first: an option is fuzzed in the first scene that reads it.
# Pseudo-scenes: the scene they run.
SCENE_NAMES = {"shell_sph": "shell"}
SCENE_ORDER = ["shock_tube", "shell", "shell_sph", "blast", "periodic_box", "free_field", "plate_wave",
               "plate_charge"]
# Help blocks that are not the program's options, or are testing aids that kill the process.
SKIPPED_BLOCKS = ("Testing aids",)

TOO_MANY = ",".join(["1"] * 13)
VALUE_CLASSES = [
    ("not_a_number", "abc"), ("nan", "nan"), ("inf", "inf"), ("minus_inf", "-inf"), ("zero", "0"),
    ("negative", "-1"), ("huge", "1e308"), ("tiny", "1e-300"), ("empty", ""),
    ("too_few", "1"), ("too_many", TOO_MANY), ("bad_list_item", "1,abc"),
]


def parse_help(text):
    """[(option, block header)] of the program's own help blocks, in order, without repeats."""
    options, seen, block, own = [], set(), "", False
    for line in text.splitlines():
        if line.startswith("----"):
            continue
        header = re.match(r"^(\S.*):\s*$", line)
        if header:
            block = header.group(1)
            own = own or block == "Run options"
            continue
        match = re.match(r"^\s+(-[A-Za-z][A-Za-z0-9_]*)", line)
        if own and match and not block.startswith(SKIPPED_BLOCKS) and match.group(1) not in seen:
            seen.add(match.group(1))
            options.append((match.group(1), block))
    return options


def scene_hint(block):
    """The scene a help block names, if any (e.g. 'Water domain (free_field scene)')."""
    lowered = block.lower()
    if "sph shell" in lowered:
        return "shell_sph"
    for scene in sorted(SCENE_BASES, key=len, reverse=True):
        if scene in lowered or scene.replace("_", " ") in lowered:
            return scene
    if "blast" in lowered:
        return "blast"
    if "shell" in lowered or "fem" in lowered or "material steel" in lowered:
        return "shell"
    if "coupling" in lowered:
        return "plate_wave"
    return None


def command_for(undex, scene, option, value, output_dir):
    if option == "-scene":  # the scene itself fuzzed: no scene's settings
        return [undex] + COMMON + ["-output_dir", output_dir, option, value]
    base = list(SCENE_BASES[scene])
    if option in base:  # the fuzzed option replaces the base's setting
        at = base.index(option)
        del base[at:at + 2]
    arguments = ["-scene", SCENE_NAMES.get(scene, scene)] + base + COMMON + ["-output_dir",
                                                                           output_dir]
    if option in arguments:
        at = arguments.index(option)
        del arguments[at:at + 2]
    return [undex] + arguments + [option, value]


def limit_memory():
    # A giant allocation fails (std::bad_alloc: a signal, reported) instead of paging the machine.
    resource.setrlimit(resource.RLIMIT_AS, (8 << 30, 8 << 30))


def run(command, cwd, timeout, memory_limit):
    """(exit status or None on a timeout, output). A start that Open MPI itself aborts before
    MPI_Init completes (a machine under load) is tried again, up to three times."""
    # Each run its own temporary directory: Open MPI keeps a singleton's session files there,
    # under the same name for every singleton, so parallel runs would share them.
    environment = dict(os.environ, TMPDIR=tempfile.mkdtemp(dir=cwd, prefix="tmp"))
    for _ in range(3):
        try:
            proc = subprocess.run(command, capture_output=True, text=True, timeout=timeout,
                                  cwd=cwd, preexec_fn=limit_memory if memory_limit else None,
                                  errors="replace", env=environment)
        except subprocess.TimeoutExpired:
            shutil.rmtree(environment["TMPDIR"], ignore_errors=True)
            return None, ""
        output = proc.stdout + proc.stderr
        if "before MPI_INIT completed" not in output:
            break
    shutil.rmtree(environment["TMPDIR"], ignore_errors=True)
    return proc.returncode, output


# A finite value that passes every check may still make the run unstable at once (a pressure of
# 1e308, a density of 1e-300): the solvers' stability checks stop it with one line naming the
# particle or the step, which is the designed outcome and is counted apart.
STABILITY_STOPS = ("unstable at step", "shell solver: non-finite or collapsed state")


def names_option(option, line):
    """True where the error line names the option, or its family as '-prefix_*'."""
    if re.search(re.escape(option) + r"(?![A-Za-z0-9_])", line):
        return True
    return any(option.startswith(family[:-1]) for family in re.findall(r"-[a-z0-9_]+_\*", line))


def judge(option, value, returncode, output):
    """None when the run behaved, else what went wrong."""
    if returncode is None:
        return "hang (timeout)"
    if returncode not in (0, 1):
        return f"exit status {returncode}"
    for marker in ("AddressSanitizer", "runtime error:", "LeakSanitizer", "PETSC ERROR"):
        if marker in output:
            return f"'{marker}' in the output"
    if returncode == 1:
        errors = [line for line in output.splitlines() if line.startswith("undex: error:")]
        if len(errors) != 1:
            return f"{len(errors)} error lines"
        stability_stop = any(stop in errors[0] for stop in STABILITY_STOPS)
        if not names_option(option, errors[0]) and not (stability_stop and finite(value)):
            return f"the error line does not name {option}: {errors[0]!r}"
    return None


def finite(value):
    """False where the value, or an item of it, is an infinite or NaN number."""
    for item in value.split(","):
        try:
            if not math.isfinite(float(item)):
                return False
        except ValueError:
            pass
    return True


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--undex", required=True)
    parser.add_argument("--mpiexec")
    parser.add_argument("--source-dir")
    parser.add_argument("--all", action="store_true", help="every value class on every option")
    parser.add_argument("--classes-per-option", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=60)
    parser.add_argument("--no-memory-limit", action="store_true",
                        help="no address-space limit (sanitizer builds reserve a lot of it)")
    args = parser.parse_args()
    # One process without a launcher: Open MPI's singleton start without its helper daemon.
    os.environ.setdefault("OMPI_MCA_ess_singleton_isolated", "1")
    undex = os.path.abspath(args.undex)
    memory_limit = not args.no_memory_limit
    work = tempfile.mkdtemp(prefix="undex_options_fuzz_")
    help_text = subprocess.run([undex, "-help"], capture_output=True, text=True,
                               cwd=work).stdout
    options = parse_help(help_text)
    if len(options) < 50:
        print(f"only {len(options)} options parsed from undex -help")
        return 1

    # Where each option is read: its block's scene first, then the others, cheapest first; an
    # option that no scene reads is reported.
    def home_of(item):
        option, block = item
        hint = scene_hint(block)
        for scene in ([hint] if hint else []) + [s for s in SCENE_ORDER if s != hint]:
            probe_dir = os.path.join(work, "probe" + option)
            code, output = run(command_for(undex, scene, option, "", probe_dir), work,
                               args.timeout, memory_limit)
            shutil.rmtree(probe_dir, ignore_errors=True)
            if code is not None and f"unknown option {option} " not in output:
                return option, scene
        return option, None

    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        homes = dict(pool.map(home_of, options))
    unread = [option for option, scene in homes.items() if scene is None]

    runs = []
    for index, (option, _) in enumerate(options):
        if homes[option] is None:
            continue
        if args.all:
            chosen = VALUE_CLASSES
        else:
            k = min(args.classes_per_option, len(VALUE_CLASSES))
            chosen = [VALUE_CLASSES[(index * k + j) % len(VALUE_CLASSES)] for j in range(k)]
        runs += [(option, name, value) for name, value in chosen]

    def fuzz(item):
        number, (option, name, value) = item
        output_dir = os.path.join(work, f"run{number}")
        command = command_for(undex, homes[option], option, value, output_dir)
        code, output = run(command, work, args.timeout, memory_limit)
        shutil.rmtree(output_dir, ignore_errors=True)
        return option, name, command, code, judge(option, value, code, output), output

    failures, outcomes = [], {"exit 0": 0, "exit 1 naming the option": 0,
                              "exit 1 by a stability check": 0}
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for option, name, command, code, problem, output in pool.map(fuzz, enumerate(runs)):
            if problem:
                failures.append((option, name, command, problem, output))
            elif code == 0:
                outcomes["exit 0"] += 1
            elif any(stop in output for stop in STABILITY_STOPS) and not names_option(
                    option, [line for line in output.splitlines()
                             if line.startswith("undex: error:")][0]):
                outcomes["exit 1 by a stability check"] += 1
            else:
                outcomes["exit 1 naming the option"] += 1

    scenes = {}
    for scene in homes.values():
        scenes[scene] = scenes.get(scene, 0) + 1
    # An option no scene reads in its fast settings (a module not yet wired to a scene) is named
    # here but not fuzzed: it cannot be reached from the command line.
    print(f"{len(options)} options from undex -help, {len(unread)} read by no scene "
          f"{unread if unread else ''}; fuzzed in: "
          + ", ".join(f"{scene} {count}" for scene, count in scenes.items() if scene))
    fuzzed = max(1, len(options) - len(unread))
    print(f"{len(runs)} runs ({len(runs) / fuzzed:.1f} per option, "
          f"{'all' if args.all else args.classes_per_option} of {len(VALUE_CLASSES)} value "
          f"classes) and {len(options)} probes: "
          + ", ".join(f"{name} {count}" for name, count in outcomes.items())
          + f", failures {len(failures)}")
    for option, name, command, problem, output in failures:
        print(f"FAILED {option} ({name}): {problem}\n  {' '.join(repr(a) if not a else a for a in command)}")
        print("  " + "\n  ".join(output.strip().splitlines()[-4:]))
    shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
