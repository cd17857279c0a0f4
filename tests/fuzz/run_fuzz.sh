#!/usr/bin/env bash
# Runs the libFuzzer harnesses of tests/fuzz: first every committed input of corpus/<harness>/
# (seeds and the regression inputs of defects found), then SECONDS of fuzzing per harness from a
# seed corpus of the project's own files. Fails on any crash, hang, leak-free sanitizer report or
# out-of-memory; the offending input is left in $UNDEX_FUZZ_ARTIFACTS (default build-fuzz/artifacts).
#   tests/fuzz/run_fuzz.sh BUILD_DIR SECONDS [UNDEX_BINARY] [HARNESS...]
# BUILD_DIR holds the harnesses (cmake -DUNDEX_FUZZ=ON with clang); UNDEX_BINARY, where given,
# writes a short run's checkpoint.h5 as a seed of the checkpoint harness.
set -euo pipefail
build_dir=$(cd "$1" && pwd)
seconds=$2
undex=${3:-}
shift $(($# < 3 ? $# : 3))
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(gmsh options_file checkpoint)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
artifacts=${UNDEX_FUZZ_ARTIFACTS:-$build_dir/artifacts}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$artifacts"
# One MPI process without a launcher; PETSc's and libyaml's leaks on error paths are not crashes.
# A request of absurd size returns NULL, as malloc does outside the sanitizer (HDF5 asks for one
# of 2^63 bytes on some corrupted files, and then fails the open); what our code allocates and
# touches stays bounded by the RSS limit.
export OMPI_MCA_ess_singleton_isolated=1
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=0:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TMPDIR=$work

# Seeds: the committed corpus plus the project's own files.
seed_corpus() {
  local harness=$1 directory=$2 file i=0
  mkdir -p "$directory"
  cp "$source_dir/tests/fuzz/corpus/$harness"/* "$directory"/
  case $harness in
  gmsh)
    cp "$source_dir"/tests/cli/fixtures/*.msh "$source_dir"/tests/cli/*.msh "$directory"/ ;;
  options_file)
    # First byte odd: YAML.
    for file in "$source_dir"/cases/*/case.yaml "$source_dir"/tests/cli/fixtures/*.yaml; do
      { printf '\001'; cat "$file"; } >"$directory/yaml_$((i++))"
    done ;;
  checkpoint)
    # First byte even: the raw file.
    if [ -n "$undex" ]; then
      "$undex" -scene shock_tube -shock_tube_n_left 16 -max_steps 3 -progress_interval 1000 \
        -output_dir "$work/run" >/dev/null
      { printf '\000'; cat "$work/run/checkpoint.h5"; } >"$directory/raw_shock_tube"
    fi ;;
  esac
}

status=0
for harness in "${harnesses[@]}"; do
  binary=$build_dir/tests/fuzz/fuzz_$harness
  corpus=$work/corpus_$harness
  seed_corpus "$harness" "$corpus"
  limits=(-rss_limit_mb=4096 -malloc_limit_mb=65536 -timeout=30)
  echo "== fuzz_$harness: $(ls "$corpus" | wc -l) seed inputs, then ${seconds} s of fuzzing"
  if ! "$binary" "${limits[@]}" "$source_dir/tests/fuzz/corpus/$harness"/* >"$work/replay.log" 2>&1; then
    tail -40 "$work/replay.log"
    status=1
    continue
  fi
  # PETSc's YAML reader leaks its parser on every malformed file (about 70 kB): the options-file
  # harness runs in libFuzzer's fork mode, in child processes that are replaced as they grow.
  mode=()
  [ "$harness" = options_file ] && mode=(-fork=1 -ignore_ooms=1)
  if ! "$binary" "${limits[@]}" "${mode[@]}" -max_total_time="$seconds" -seed=1 \
    -print_final_stats=1 -artifact_prefix="$artifacts/${harness}_" "$corpus" \
    >"$work/fuzz.log" 2>&1; then
    grep -v '^#' "$work/fuzz.log" | tail -40
    status=1
  fi
  # (fork mode reports its executions on its progress lines: "#N: cov: ... exec/s ...")
  grep -E '^stat::number_of_executed_units' "$work/fuzz.log" ||
    grep -E '^#[0-9]+: ' "$work/fuzz.log" | tail -1 || true
done
exit $status
