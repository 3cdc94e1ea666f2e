#!/usr/bin/env bash
# Installs what uavca needs from Debian's packages (nothing else is downloaded) and builds it
# into build/: the targets named (`bash scripts/setup.sh uavca`: the command alone, what the main
# job needs), or with none every target (the tests and benchmarks too). Safe to run again:
# packages already present are not fetched twice, and nothing built is built again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build g++            # the toolchain
  nlohmann-json3-dev libcli11-dev  # scenario/result JSON, the command line
  libgtest-dev libgmock-dev        # tests
  libbenchmark-dev                 # benchmarks
  libsqlite3-dev                   # the studies' results store
  zlib1g-dev                       # deflate for the replay pages (browsers inflate it natively)
  coinor-libcbc-dev pkg-config     # the MILP planner's solver (COIN-OR CBC)
  libgeographiclib-dev             # geodetic <-> local metres for the test bed's course files
  python3-matplotlib               # the studies' figures (run by /usr/bin/python3)
  libopenmpi-dev openmpi-bin       # mpirun -np K uavca study
  pybind11-dev python3-dev python3-numpy  # the Python module (python/), for /usr/bin/python3
  python3-pandas python3-pytest    # its study results as DataFrames; its tests
)
bash scripts/install_packages.sh setup "${packages[@]}"

build_type=${UAVCA_BUILD_TYPE:-Release}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type" -DUAVCA_WITH_MPI=ON \
  ${UAVCA_CMAKE_ARGS:-} >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build --parallel "$(nproc)" "${targets[@]}"
