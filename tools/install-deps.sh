#!/usr/bin/env bash
# Installs every Debian package hdStylized builds, tests, fuzzes and benchmarks with, on a bare
# Debian 12 (tools/fresh-check.sh proves the list complete: nothing else is assumed installed).
# Runs apt-get as root, through sudo otherwise. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libosd-dev                       # OpenSubdiv: refinement, stencils, limit evaluation
  libopenimageio-dev libopenexr-dev libimath-dev   # every image read and write
  libpng-dev                       # PNG frames without loading OpenImageIO (tools/png_writer.h)
  libglm-dev                       # math, shared by C++ and the GLSL formulas
  libepoxy-dev libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri  # headless EGL + GL 4.5
  libopengl-dev                    # libOpenGL.so: CMake's FindOpenGL requires it with EGL
  libtinygltf-dev nlohmann-json3-dev libstb-dev    # glTF assets
  libpugixml-dev                   # MaterialX (.mtlx) looks, read as layers
  liblz4-dev                       # binary USD: crate sections and arrays are LZ4 blocks
  libzip-dev                       # .usdz packages (zip archives), see docs/crate.md
  libgtest-dev libbenchmark-dev    # tests and benchmarks
  python3 python3-matplotlib       # stage generators; plots of the accuracy report
  pybind11-dev python3-dev python3-numpy   # the Python module (python/): bindings, numpy AOVs
  python3-pytest python3-openimageio       # its tests: pytest, the CLI's EXRs read from Python
  clang-14 libclang-rt-14-dev      # libFuzzer + sanitizers
  slurm-wlm munge                  # the farm test's single-node Slurm (tests/farm/)
  libxml2-utils                    # xmllint: OpenCue job specs checked against its DTD
  libboost-dev                     # Boost.Beast (HTTP + WebSocket) for `hdstylized serve`
  chromium chromium-driver python3-selenium  # serve's browser tests: real clicks and drags
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
# dpkg's per-package lines go to a log, shown only if the install fails.
log="$(mktemp "${TMPDIR:-/tmp}/hds-install-deps.XXXXXX")"
echo "install-deps: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
# munge's and slurm's packages start their daemons on install; the tests start their own in a
# temporary folder (tests/farm/slurm_fixture.sh), so none is started here: a policy-rc.d that
# refuses (Debian's way, as in chroots), only while installing and only if there is none.
policy=/usr/sbin/policy-rc.d
if [ ! -e "$policy" ]; then
  printf '#!/bin/sh\n# install-deps.sh: no service starts while installing\nexit 101\n' |
    $sudo tee "$policy" >/dev/null
  $sudo chmod 755 "$policy"
  trap '$sudo rm -f "$policy"' EXIT
fi
if ! { $sudo apt-get -o Acquire::Retries=3 update -qq &&
       $sudo apt-get -o Acquire::Retries=3 install -y -qq --no-install-recommends "${missing[@]}"; } \
     >"$log" 2>&1; then
  cat "$log" >&2
  echo "install-deps: apt-get failed (log above)" >&2
  rm -f "$log"
  exit 1
fi
rm -f "$log"
