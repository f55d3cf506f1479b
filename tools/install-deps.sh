#!/usr/bin/env bash
# Installs every Debian 12 package verletbox's build, tests and tools need. Idempotent.
set -euo pipefail

packages=(
  build-essential cmake pkg-config   # compiler and build
  libtomlplusplus-dev                # scene files (TOML)
  libcli11-dev                       # command line
  libfmt-dev                         # formatting (g++ 12 has no std::format)
  libgtest-dev                       # tests
  libbenchmark-dev                   # micro-benchmarks
  libosmesa6-dev                     # off-screen OpenGL: OSMesa back end (Mesa llvmpipe)
  libegl-dev libegl-mesa0            # off-screen OpenGL: EGL surfaceless back end (--gl egl)
  libstb-dev                         # PNG encode/decode
  zlib1g-dev                         # the PNG encoder's deflate
  libbox2d-dev                       # the Box2D 2.4.1 reference
  gnuplot-nox                        # the plots of `verletbox report`
  ffmpeg                             # `run --video` (H.264); its tests decode with ffprobe
  pybind11-dev python3-dev           # the Python module
  python3-numpy python3-pytest       # its arrays and its tests
  clang libclang-rt-14-dev           # libFuzzer harnesses (tools/fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install-deps: all ${#packages[@]} packages present"
