#!/usr/bin/env bash
# Installs the Debian packages doodle needs (quietly, only when missing), then configures and builds.
# Usage: scripts/setup.sh [extra cmake args...]   Environment: BUILD_DIR (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(cmake g++ pkg-config ninja-build libglm-dev nlohmann-json3-dev libfast-float-dev libgtest-dev libbenchmark-dev
          libglfw3-dev libimgui-dev libtinygltf-dev libstb-dev libegl-dev libgles-dev
          libgl1-mesa-dev libssl-dev ffmpeg xvfb xdotool imagemagick clang-format)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
build_dir=${BUILD_DIR:-build}
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
elif (($#)); then
  cmake -S . -B "$build_dir" "$@" >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)"
# Khronos' glTF validator and three.js (a real glTF client) for the export tests, from npm.
tools="$build_dir/node_tools"
if command -v npm >/dev/null 2>&1 && { [ ! -f "$tools/node_modules/gltf-validator/package.json" ] ||
                                      [ ! -f "$tools/node_modules/three/package.json" ]; }; then
  mkdir -p "$tools"
  npm install --prefix "$tools" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10 three@0.187.0 >/dev/null 2>&1 ||
    echo "setup: npm could not install gltf-validator and three; the glTF validation tests will skip" >&2
fi
