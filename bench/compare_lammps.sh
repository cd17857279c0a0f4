#!/usr/bin/env bash
# Alternating side-by-side runs of undex's SPH throughput benchmark and LAMMPS's SPH package on
# the same 64,000-particle periodic box (docs/performance.md): each round runs every given
# sph_throughput binary (continuity and summation, 1 and 2 ranks), then LAMMPS (1 and 2 ranks),
# and prints one line per run in M particle-steps/s. UNDEX_OPTIONS (e.g. "-sph_precision mixed")
# is added to every undex run.
#   bench/compare_lammps.sh ROUNDS LMP_BINARY SPH_THROUGHPUT [SPH_THROUGHPUT ...]
set -euo pipefail
if [ "$#" -lt 3 ]; then
  echo "usage: $0 ROUNDS LMP_BINARY SPH_THROUGHPUT [SPH_THROUGHPUT ...]" >&2
  exit 1
fi
rounds=$1 lammps=$2
shift 2
input="$(cd "$(dirname "$0")" && pwd)/lammps/in.sph_box"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The benchmark's third line holds the rate; its fifth line ends with cpu/wall.
read -r -a undex_options <<<"${UNDEX_OPTIONS:-}"
undex_rate() { "$@" -bench_n 40 -bench_steps 40 "${undex_options[@]}" 2>&1 | awk 'NR==3{rate=$3} NR==5{cpu=$NF} END{print rate, "cpu/wall", cpu}'; }
# LAMMPS: 64,000 particles x 100 steps over the second "Loop time".
lammps_rate() { "$@" -in "$input" -log none 2>&1 | awk '/Loop time/{t=$4} END{printf "%.3f\n", 6.4/t}'; }
for round in $(seq "$rounds"); do
  for binary in "$@"; do
    for density in continuity summation; do
      echo "round $round $binary 1 rank $density $(undex_rate "$binary" -sph_density "$density")"
      echo "round $round $binary 2 ranks $density $(undex_rate mpiexec -n 2 --oversubscribe "$binary" -sph_density "$density")"
    done
  done
  echo "round $round lammps 1 rank continuity $(lammps_rate "$lammps")"
  echo "round $round lammps 2 ranks continuity $(lammps_rate mpiexec -n 2 --oversubscribe "$lammps")"
done
