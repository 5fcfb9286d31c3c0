#!/usr/bin/env bash
# Installs every Debian 12 package auvnet needs, then configures and builds it in ./build.
# Usage: scripts/setup.sh            (as root, or with sudo available)
# The test command that follows is: ctest --test-dir build --output-on-failure -j2
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  # geometry layer
  libeigen3-dev libnanoflann-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libassimp-dev libhdf5-dev
  libopencv-dev
  # interop headers (lib/geometry/include/auvnet/geometry/interop): their tests and the example
  libopenmesh-dev
  # apps: CLI parsing, presets, logging, JSON manifests
  libcli11-dev libtomlplusplus-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  # learner: LibTorch runs its matrix products through libblas.so.3; the OpenMP OpenBLAS
  # is several times faster than the reference BLAS that is chosen otherwise. The MLPs' fp32
  # layers call oneDNN (libdnnl-dev: the headers of the oneDNN LibTorch loads).
  libtorch-dev libopenblas0-openmp libdnnl-dev
  # data-parallel auv-fit (lib/learn/data_parallel.h): c10d's Gloo process group is in LibTorch,
  # but its header includes Gloo's, which libtorch-dev does not pull in
  libgloo-dev
  # tests: GoogleTest, and h5py to check that the reference PyTorch code can read our files
  libgtest-dev python3-h5py python3-numpy
  # the Python package (bindings/python): pybind11 and the headers of Debian's python3
  pybind11-dev python3-dev
  # fuzzing (fuzz/, issue 21): libFuzzer, AddressSanitizer and UBSan come with clang-16's runtime
  # (Debian's default clang is 14)
  clang-16 libclang-rt-16-dev
  # the results pages (lib/texture/results_page.h) are tested in headless Chromium
  # (tests/viewer); the viewer they embed is vendored (third_party/model-viewer)
  chromium
)
# Khronos's glTF validator (npm, below) checks every GLB the tools write. The machine image ships
# its own Node.js and npm, which conflict with Debian's npm package: take Debian's only where
# there is none.
command -v npm >/dev/null || PACKAGES+=(nodejs npm)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}"

cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
# The validator is a JavaScript package, pinned; the reliability tests find it in build/tools.
npm install --prefix build/tools --no-audit --no-fund --no-save gltf-validator@2.0.0-dev.3.10
# The fuzz tree (fuzz/README.md): the parsers of outside input under libFuzzer, ASan and UBSan,
# built with clang-16 (no apps, tests or LibTorch-heavy libraries); ctest's fuzz_smoke_* tests
# run each of its fuzzers for a few seconds.
cmake -S . -B build-fuzz -G Ninja -DAUVNET_FUZZ=ON -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16
cmake --build build-fuzz -j"$(nproc)"
