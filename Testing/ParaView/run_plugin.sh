#!/usr/bin/env bash
# The ParaView plugin (Plugins/ParaView, built by Utilities/setup.sh against
# ParaView's own VTK) loaded by pvbatch: its readers and filters run the
# pipeline of plugin_pipeline.py on a demo corpus and give what the toolkit's
# own build gives (plugin_reference.py, Debian's python3 and VTK 9.1).
# Skips (125) where ParaView is not installed; fails where it is and the
# plugin was not built.
#   run_plugin.sh ARTICULATE PYTHON ARTICULATE_PYTHONPATH PARAVIEW_PYTHON PLUGIN WORK
set -euo pipefail
articulate="$1" python="$2" articulate_pythonpath="$3" pvpython="$4" plugin="$5" work="$6"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! command -v pvbatch >/dev/null || [ ! -d "$pvpython/paraview" ]; then
  echo "ParaView (pvbatch and its Python in $pvpython) is not installed: the plugin is not tested"
  exit 125
fi
if [ ! -f "$plugin" ]; then
  echo "ParaView is installed but the plugin $plugin was not built (Utilities/setup.sh builds it)" >&2
  exit 1
fi
rm -rf "$work"
mkdir -p "$work/reference"
cd "$work"
"$articulate" demo --out demo >demo.log 2>&1 || { tail -5 demo.log >&2; exit 1; }
PYTHONPATH="$articulate_pythonpath:$here" "$python" "$here/plugin_reference.py" demo reference
PYTHONPATH="$pvpython:$here" pvbatch "$here/plugin_in_paraview.py" "$plugin" demo reference
