#!/usr/bin/env bash
# The plugin workflow of docs/writing-an-observer.md, end to end: install thicket to a
# temporary prefix, build observers/examples out of tree against the installed package, run a
# scene that loads the plugin, and check the plugin's series in the output file.
#
# Usage: plugin_out_of_tree.sh BUILD_DIR SOURCE_DIR
# Environment: CMAKE (default cmake), CMAKE_GENERATOR (default Ninja), CXX (the compiler
# thicket was built with; a plugin must use the same one), KEEP_WORKDIR=1 to keep the files.
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 BUILD_DIR SOURCE_DIR" >&2
  exit 2
fi
build_dir=$(realpath "$1")
source_dir=$(realpath "$2")
cmake=${CMAKE:-cmake}
python=/usr/bin/python3  # Debian's python3 with h5py and numpy

work=$(mktemp -d "${TMPDIR:-/tmp}/thicket_plugin_out_of_tree.XXXXXX")
if [[ "${KEEP_WORKDIR:-0}" != 1 ]]; then
  trap 'rm -rf "$work"' EXIT
else
  echo "work directory: $work"
fi
prefix=$work/prefix

# Runs a step quietly; on failure prints its log and stops.
step() {
  local name=$1
  shift
  if ! "$@" >"$work/$name.log" 2>&1; then
    echo "FAILED: $name: $*" >&2
    cat "$work/$name.log" >&2
    exit 1
  fi
}

step install "$cmake" --install "$build_dir" --prefix "$prefix"
for file in bin/thicket lib/cmake/thicket/thicketConfig.cmake lib/cmake/thicket/thicketConfigVersion.cmake \
            include/thicket/framework/plugin.hpp include/thicket/framework/version.hpp; do
  if [[ ! -e "$prefix/$file" ]]; then
    echo "FAILED: the install has no $file" >&2
    exit 1
  fi
done

configure=("$cmake" -S "$source_dir/observers/examples" -B "$work/example-build"
           -G "${CMAKE_GENERATOR:-Ninja}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix")
if [[ -n "${CXX:-}" ]]; then
  configure+=(-DCMAKE_CXX_COMPILER="$CXX")
fi
step configure-plugin "${configure[@]}"
step build-plugin "$cmake" --build "$work/example-build"
plugin=$work/example-build/example_observer.so
if [[ ! -f "$plugin" ]]; then
  echo "FAILED: building the example did not produce $plugin" >&2
  exit 1
fi

cat >"$work/scene.yaml" <<SCENE
seed: 3
particles: {count: 50, diameters: [1, 1.4]}
volume_fraction: 0.3
flow: {shear_rate: 1}
forces:
  contact: {stiffness: 1e4}
  drag: {}
integrator: {timestep: auto}
run: {strain: 0.2}
plugins: [$plugin]
observers:
  - {type: mean_speed, every: {strain: 0.05}}
SCENE

(cd "$work" && step run "$prefix/bin/thicket" run scene.yaml -o out.h5 --quiet)

step check "$python" - "$work/out.h5" <<'CHECK'
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    group = f["/observers/mean_speed"]
    speeds = group["mean_speed"][()]
    strain = group["strain"][()]
    assert speeds.ndim == 1 and len(speeds) > 0, f"mean_speed has shape {speeds.shape}"
    assert len(speeds) == len(strain), f"{len(speeds)} mean_speed entries for {len(strain)} observations"
    assert np.all(np.isfinite(speeds)), f"mean_speed not finite: {speeds}"
    assert np.all(speeds >= 0), f"mean_speed negative: {speeds}"
    status = f.attrs["status"]
    assert status == "complete", f"status is {status!r}"
print("mean_speed:", speeds)
CHECK
echo "plugin_out_of_tree: OK ($(cat "$work/check.log" | tail -1))"
