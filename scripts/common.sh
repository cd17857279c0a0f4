# Shared set-up for run.sh and test.sh: install missing Debian packages, configure and build.
# Sourced, not executed.

UNDEX_PACKAGES=(build-essential cmake pkg-config petsc-dev libeigen3-dev libhdf5-openmpi-dev
  libopenmpi-dev openmpi-bin libgtest-dev python3 python3-numpy python3-h5py python3-matplotlib
  python3-yaml gmsh clang libclang-rt-14-dev)

# Open MPI refuses to run as root without these; 2-rank runs on 2 cores need oversubscription.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
# Quiet Open MPI's warnings about missing high-speed interconnects in containers.
export OMPI_MCA_btl_base_warn_component_unused=0

undex_install_packages() {
  local missing=()
  for package in "${UNDEX_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "undex: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

# undex_build DIR [cmake args...]: configure once, then build with both cores.
undex_build() {
  local dir="$1"
  shift
  mkdir -p "$dir"
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S . -B "$dir" "$@" >"$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; return 1; }
  fi
  # Show warnings and errors only, and keep the build's exit status.
  cmake --build "$dir" -j "$(nproc)" -- --no-print-directory 2>&1 |
    grep -Ev '^\[ *[0-9]+%\]|^(Consolidate|Scanning|Built target)' || true
  return "${PIPESTATUS[0]}"
}
