#!/usr/bin/env bash
# Installs the build into a temporary prefix, builds Testing/Install against
# it with find_package(Articulate COMPONENTS ...) and runs it; then imports
# the installed Python package from a clean environment (only Debian's
# python3 and the prefix) and runs a pipeline from it. Usage:
#   run.sh BUILD_DIR WORK_DIR
set -euo pipefail
build="$1"
work="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
test -f "$prefix/lib/cmake/articulate/ArticulateConfig.cmake"
if grep -rq "$build" "$prefix/lib/cmake/articulate"; then
  echo "the installed CMake package names the build folder: not relocatable" >&2
  exit 1
fi
# The prefix moved: nothing may depend on where it was installed.
mv "$prefix" "$work/moved"
prefix="$work/moved"
cmake -S "$here" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/consumer-configure.log" 2>&1 || { cat "$work/consumer-configure.log" >&2; exit 1; }
cmake --build "$work/consumer" >"$work/consumer-build.log" 2>&1 || { cat "$work/consumer-build.log" >&2; exit 1; }
"$work/consumer/consumer"
# A missing component is refused at configure time.
mkdir -p "$work/wrong"
sed 's/COMPONENTS Simulation Model/COMPONENTS Simulation Nonsense/' "$here/CMakeLists.txt" >"$work/wrong/CMakeLists.txt"
cp "$here/consumer.cxx" "$work/wrong/"
if cmake -S "$work/wrong" -B "$work/wrong/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >"$work/wrong.log" 2>&1; then
  echo "find_package accepted a component that does not exist" >&2
  exit 1
fi
grep -q "no component Nonsense" "$work/wrong.log"
# Python from a clean environment: Debian's interpreter and the moved prefix only.
env -i PATH=/usr/bin:/bin HOME="$work" PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 - <<'PY'
import articulate
head = articulate.vtkParametricHeadSource()
head.SetPhiStep(8.0)
head.SetHeightStep(8.0)
smooth = articulate.vtkSubdivisionSurfaceFilter()
smooth.SetInputConnection(head.GetOutputPort())
smooth.Update()
faces, refined = head.GetOutput().GetNumberOfPolys(), smooth.GetOutput().GetNumberOfPolys()
print("python: %d faces, smoothed %d" % (faces, refined))
assert faces > 0 and refined > 3 * faces
PY
# The installed page writer finds its three.js in the moved prefix by itself.
test -f "$prefix/share/articulate/three/build/three.module.js"
test -f "$prefix/share/articulate/three/examples/jsm/loaders/GLTFLoader.js"
env -i PATH=/usr/bin:/bin HOME="$work" PYTHONPATH="$prefix/lib/python3/dist-packages" \
  /usr/bin/python3 - "$build/Modules/Export/Testing/Cxx/TestGLTFAnimation.glb" "$work/page.html" <<'PY'
import sys
import articulate
page = articulate.vtkAnimationPageWriter()
page.SetGLBFile(sys.argv[1])
page.SetFileName(sys.argv[2])
assert page.Write(), page.GetErrorMessage()
text = open(sys.argv[2]).read()
assert "data:text/javascript;base64," in text and page.GetSize() > 1000000, "three.js is not in the page"
print("the installed page writer: %d bytes" % page.GetSize())
PY
echo "install checks passed"
