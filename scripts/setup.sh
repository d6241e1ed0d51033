#!/usr/bin/env bash
# Installs what tents needs to build and test, from Debian packages. Idempotent: when every
# package is already there it does nothing (no network).
set -euo pipefail

packages=(
  cmake ninja-build g++ make python3
  libboost-dev libgmp-dev
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev
  libopenmesh-dev libcli11-dev nlohmann-json3-dev
  libtbb-dev  # oneTBB: tents certify on every core (serial without it)
  libcgal-dev  # test-only: meshes_cgal_tests checks the A15 template (never linked into tents)
  clang libclang-rt-14-dev
  coq
  ocaml ocaml-findlib libzarith-ocaml-dev  # tents-refcert: the Coq certifier extracted (proofs/refcert)
  gappa libcoq-gappa libcoq-flocq  # proofs/gappa: the filter's bounds, checked by Coq
  time  # /usr/bin/time: CPU seconds per target in fuzz/campaign.sh
  gmsh  # meshes/geo/*.geo meshed at test time (cli.gmsh_meshes, scripts/compare_modes.sh)
  pybind11-dev python3-dev python3-numpy python3-meshio python3-pytest  # the Python module
  librsvg2-bin  # rsvg-convert: tents render --png (cli.render checks the PNG)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
