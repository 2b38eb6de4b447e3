#!/usr/bin/env bash
# Builds the Debian package of the build (cpack -G DEB), checks its Depends
# name Debian's VTK and the packages it runs without linking, unpacks it into
# a temporary root (dpkg -x: the machine's /usr stays as it is) and runs
# `articulate --version`, a short pipeline and `import articulate` from there.
#   deb.sh BUILD_DIR WORK_DIR
set -euo pipefail
build="$1"
work="$2"
rm -rf "$work"
mkdir -p "$work"
(cd "$build" && cpack -G DEB -B "$work/package") >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log" >&2; exit 1; }
deb=$(ls "$work"/package/articulate_*_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
for needed in libvtk9.1 python3-vtk9 pocketsphinx-en-us ffmpeg libpocketsphinx3 libespeak-ng1; do
  case ", $depends," in
    *", $needed"[\ ,]*) ;;
    *) echo "$deb: Depends lacks $needed: $depends" >&2; exit 1 ;;
  esac
done
dpkg -x "$deb" "$work/root"
root="$work/root"
version=$("$root/usr/bin/articulate" --version)
case "$version" in
  *"$(dpkg-deb -f "$deb" Version)"*) ;;
  *) echo "articulate --version says '$version'" >&2; exit 1 ;;
esac
(cd "$work" && "$root/usr/bin/articulate" simulate -o corpus --count 1 --size 64x48 >/dev/null \
  && "$root/usr/bin/articulate" info corpus | grep -q "1 sequences")
env -i PATH=/usr/bin:/bin HOME="$work" PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 - <<'PY'
import articulate
head = articulate.vtkParametricHeadSource()
head.SetPhiStep(8.0)
head.SetHeightStep(8.0)
head.Update()
assert head.GetOutput().GetNumberOfPoints() > 100
print("the package's Python: %d vertices" % head.GetOutput().GetNumberOfPoints())
PY
echo "Debian package checks passed: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB"
