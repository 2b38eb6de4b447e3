#!/usr/bin/env bash
# Sets Articulate up on a Debian 12 machine and runs what is asked:
#   Utilities/setup.sh demo    install, build, run `articulate demo`
#   Utilities/setup.sh test    install, build, run the whole test suite
#   Utilities/setup.sh build   install and build only
#   Utilities/setup.sh packages  install the Debian and npm packages only
# Idempotent: packages already present are not reinstalled, the build folder
# is reused (ccache speeds rebuilds). Environment:
#   ARTICULATE_BUILD_DIR  build folder (default: build)
#   ARTICULATE_JOBS       parallel jobs (default: number of cores)
set -euo pipefail

action="${1:-build}"
case "$action" in
  demo|test|build|packages) ;;
  *) echo "usage: $0 demo|test|build|packages" >&2; exit 2 ;;
esac

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ARTICULATE_BUILD_DIR:-$root/build}"
jobs="${ARTICULATE_JOBS:-$(nproc)}"

say() { printf '[setup] %s\n' "$*"; }

# ---------------------------------------------------------------- packages
mapfile -t packages < <(grep -v -E '^\s*(#|$)' "$root/Utilities/debian-packages.txt")
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
apt_install() {
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "[setup] need root (or sudo) to install: $*" >&2; exit 1; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "$@"
}
if ((${#missing[@]})); then
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  apt_install "${missing[@]}"
else
  say "all ${#packages[@]} Debian packages present"
fi

# ---------------------------------------------------------------- ParaView's SDK
# python3-paraview conflicts with python3-vtk9 (both ship vtkmodules), and
# paraview-dev's CMake package checks python3-paraview's files: so ParaView,
# its development files and its Python are unpacked into the build folder
# (never installed), for pvbatch in the tests and for the plugin's build.
sdk="$build/paraview-sdk"
if command -v pvbatch >/dev/null && [ ! -f "$sdk/.complete" ]; then
  say "unpacking ParaView's SDK (paraview, paraview-dev, python3-paraview) into $sdk"
  rm -rf "$sdk" "$build/paraview-deb"
  mkdir -p "$build/paraview-deb"
  if (cd "$build/paraview-deb" && apt-get download -q paraview paraview-dev python3-paraview) >/dev/null 2>&1; then
    for deb in "$build"/paraview-deb/*.deb; do dpkg -x "$deb" "$sdk"; done
    touch "$sdk/.complete"
  else
    say "ParaView's packages could not be fetched: the ParaView tests will skip"
  fi
fi

# ---------------------------------------------------------------- npm
# The glTF validator (the tests check every exported .glb with it) and three.js
# (inlined into the exported HTML player), pinned in Utilities/npm/package.json.
if ! command -v npm >/dev/null; then
  say "installing Debian's npm"
  apt_install npm
fi
mkdir -p "$build/npm"
if ! cmp -s "$root/Utilities/npm/package.json" "$build/npm/package.json" || [ ! -d "$build/npm/node_modules" ]; then
  say "installing the npm packages of Utilities/npm/package.json into $build/npm"
  cp "$root/Utilities/npm/package.json" "$build/npm/package.json"
  (cd "$build/npm" && npm install --no-audit --no-fund --loglevel=error) >"$build/npm/install.log" 2>&1 \
    || { cat "$build/npm/install.log" >&2; exit 1; }
fi

[ "$action" = packages ] && exit 0

# ---------------------------------------------------------------- configure, build
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# Debian's VTK wrapping only works with Debian's own interpreter, not the
# python3 that may come first on PATH.
mkdir -p "$build"
say "configuring in $build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}" >"$build/configure.log" 2>&1 \
  || { cat "$build/configure.log" >&2; exit 1; }
say "building with $jobs jobs"
cmake --build "$build" -j "$jobs"

# The ParaView plugin (Plugins/ParaView): a project of its own, against
# ParaView's VTK from the SDK above, in $build/paraview-plugin.
if [ -f "$sdk/.complete" ]; then
  say "configuring and building the ParaView plugin in $build/paraview-plugin"
  cmake -S "$root/Plugins/ParaView" -B "$build/paraview-plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DParaView_DIR="$sdk/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11" "${launcher[@]}" \
    >"$build/paraview-plugin-configure.log" 2>&1 || { cat "$build/paraview-plugin-configure.log" >&2; exit 1; }
  cmake --build "$build/paraview-plugin" -j "$jobs"
fi

# ---------------------------------------------------------------- run
case "$action" in
  demo)
    say "running articulate demo"
    "$build/bin/articulate" demo --out "$build/demo"
    ;;
  test)
    say "running the test suite"
    cd "$build"
    # Render windows need an X server: Xvfb for the whole run. -noreset: by
    # default Xvfb resets when its last client leaves, and a render test
    # starting during the reset (pvbatch, with -j 2) gets "bad X server connection".
    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" ctest --output-on-failure -j "$jobs"
    ;;
esac
