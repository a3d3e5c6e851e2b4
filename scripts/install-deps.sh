#!/usr/bin/env bash
# Installs what bedshear needs on Debian 12, only what is missing. Needs root (or sudo).
set -euo pipefail
pkgs=(cmake g++ make pkg-config clang-tidy clang-format
      libeigen3-dev libsundials-dev libgsl-dev libhdf5-dev libosmesa6-dev libgtest-dev
      libbenchmark-dev libtoml11-dev libcli11-dev libfmt-dev libpng-dev
      libfreetype-dev libfontconfig-dev fonts-dejavu-core
      python3 python3-matplotlib python3-h5py python3-numpy
      libxml2-utils paraview python3-paraview  # xmllint and pvpython read run.xmf (tests/io)
      snakemake python3-yaml python3-toml      # the campaigns (workflow/)
      slurm-wlm munge                          # its SLURM path, tested on a private cluster
      liggghts)                                # export-liggghts / import tests (tests/interop)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
