#!/usr/bin/env bash
# Installs what uavmarl needs to build, test and post-process on Debian 12, with apt-get.
# Idempotent and silent when everything is already there.
set -euo pipefail

packages=(
  g++ cmake ninja-build git pkg-config
  libeigen3-dev libboost-dev libboost-program-options-dev
  libhdf5-dev hdf5-tools libtbb-dev libgtest-dev libdnnl-dev
  # oneDNN's CMake package looks for OpenCL; libdnnl-dev only recommends its headers
  ocl-icd-opencl-dev
  python3 python3-h5py python3-pandas python3-matplotlib
  # serve: Beast is part of libboost-dev; JSON; the page's browser test
  nlohmann-json3-dev chromium
  # the Python module and its PyTorch example; episode videos
  python3-dev python3-numpy python3-pybind11 pybind11-dev python3-torch python3-pil ffmpeg
  # cities from OpenStreetMap; bzip2 for .osm.bz2 extracts (gzip is in every Debian)
  libosmium2-dev osmium-tool bzip2
  # the Slurm test: a one-node cluster on localhost
  slurm-wlm munge
  # cpack -G DEB: dpkg-shlibdeps computes the package's dependencies, file tells it the ELF files
  dpkg-dev file
)

# --list prints the packages and changes nothing (tests/setup/setup_packages_test.py reads it).
if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "setup.sh: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
