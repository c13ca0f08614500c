#!/usr/bin/env bash
# Installs every system package wrft needs on Debian 12 (apt-get only). Idempotent: packages already
# present are skipped, so a second run does nothing and prints nothing. Run as root (or via sudo).
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git ccache
  sumo sumo-tools
  # import-osm reads OpenStreetMap PBF and bzip2 extracts through these; python-osmnx-doc holds
  # two real OSM extracts (West Oakland, a German village) that a CTest imports.
  osmium-tool bzip2 python-osmnx-doc
  libtorch-dev libgloo-dev
  # LibTorch's matrix products go through libblas.so.3; Debian's default is the reference BLAS,
  # 5x slower for WorldRFT's inference. OpenBLAS (OpenMP build: it obeys torch's thread count)
  # takes over the libblas.so.3 alternative when installed (docs/worldrft.md, "Speed").
  libopenblas0-openmp
  libfcl-dev libgeos-dev libccd-dev
  libosmesa6-dev libegl-dev libgl-dev
  libopencv-dev
  libeigen3-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium
  xvfb xauth
  python3-dev pybind11-dev python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps.sh: need root to install: ${missing[*]}" >&2; exit 1
  fi
fi

log=$(mktemp /tmp/wrft-install-deps.XXXXXX.log)
export DEBIAN_FRONTEND=noninteractive
if ! { $SUDO apt-get update -qq && \
       $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
  echo "install-deps.sh: apt-get failed installing: ${missing[*]}" >&2
  echo "--- last lines of $log ---" >&2
  tail -n 20 "$log" >&2
  exit 1
fi
rm -f "$log"
