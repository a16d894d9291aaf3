#!/usr/bin/env bash
# Installs every build, test and run dependency of docksim on Debian 12 with apt-get.
# Non-interactive and idempotent: packages already present are left as they are.
# Usage: sudo tools/install-deps.sh   (as root, sudo is not needed)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libbullet-extras-dev   # Bullet 3.24; the float64 build comes with libbullet-dev
  libeigen3-dev
  libassimp-dev
  libosmesa6-dev libgl-dev libglu1-mesa-dev
  liboctomap-dev
  libyaml-cpp-dev
  libcli11-dev
  libspdlog-dev libfmt-dev
  nlohmann-json3-dev
  libpng-dev zlib1g-dev
  libfreetype-dev fonts-dejavu-core    # the renderer's text: FreeType with DejaVu Sans (found at configure time)
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev  # MP4 videos (render --animate, run --videos)
  libgif-dev                           # GIF videos
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  libmujoco-dev libqhull-dev           # the MuJoCo peer of bench/mujoco_peer_bench.cpp (Debian's MuJoCo
                                       # CMake config names qhull's headers)
  python3-numpy python3-matplotlib
  pybind11-dev python3-dev python3-pytest # the Python package (python/) and its tests (tests/python)
  python3-setuptools python3-wheel python3-venv python3-pip  # `pip install .` offline (README, "Python")
  openmpi-bin libopenmpi-dev           # MPI: docksim sweep --executor mpi, data-parallel PPO (README, "Sweeps")
  slurm-wlm munge                      # Slurm: --executor slurm, and the one-node test cluster (tests/sweep)
  python3-scipy                        # tests/sweep/check_rliable.py: rliable's metrics recomputed with scipy
  clang-14 libclang-rt-14-dev          # the fuzz preset: libFuzzer (libclang_rt.fuzzer), ASan and UBSan for clang (tests/fuzz)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
