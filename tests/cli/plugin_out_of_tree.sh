#!/usr/bin/env bash
# The plugin workflows of docs/writing-an-observer.md and docs/writing-a-force.md, end to end:
# install thicket to a temporary prefix, build observers/examples and physics/examples out of
# tree against the installed package, run scenes that load the plugins, and check what they
# wrote in the output files.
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

# Builds the example plugin in SOURCE_FOLDER against the install into $work/NAME-build and
# checks it produced LIBRARY.so.
build_example() {
  local name=$1 source_folder=$2 library=$3
  local configure=("$cmake" -S "$source_dir/$source_folder" -B "$work/$name-build"
                   -G "${CMAKE_GENERATOR:-Ninja}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix")
  if [[ -n "${CXX:-}" ]]; then
    configure+=(-DCMAKE_CXX_COMPILER="$CXX")
  fi
  step "configure-$name" "${configure[@]}"
  step "build-$name" "$cmake" --build "$work/$name-build"
  if [[ ! -f "$work/$name-build/$library.so" ]]; then
    echo "FAILED: building $source_folder did not produce $work/$name-build/$library.so" >&2
    exit 1
  fi
}

build_example plugin observers/examples example_observer
plugin=$work/plugin-build/example_observer.so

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

# The force plugin (physics/examples): the screened repulsion of Mari et al. 2014 with the
# critical load model, in a short sheared run.
build_example force physics/examples example_repulsion
force_plugin=$work/force-build/example_repulsion.so
cat >"$work/force-scene.yaml" <<SCENE
seed: 4
particles: {count: 200, diameters: [1, 1.4]}
volume_fraction: 0.45
flow: {shear_rate: 1, stokes_number: 0.1}
forces:
  contact: {stiffness: 1e4, friction: 0.5, critical_load: 0.5}
  drag: {}
  repulsion: {force: 0.5, screening_length: 0.02}
run: {strain: 0.3}
plugins: [$force_plugin]
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 0.1}}
  - {type: mobilization, every: {strain: 0.05}, after: {strain: 0.1}}
SCENE
(cd "$work" && step list-force "$prefix/bin/thicket" list --plugin "$force_plugin")
grep -q "screening_length" "$work/list-force.log" || { echo "FAILED: thicket list does not show the force plugin's keys" >&2; cat "$work/list-force.log" >&2; exit 1; }
(cd "$work" && step run-force "$prefix/bin/thicket" run force-scene.yaml -o force.h5 --quiet)

step check-force "$python" - "$work/force.h5" <<'CHECK'
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["status"] == "complete", f"status is {f.attrs['status']!r}"
    rheology = f["/observers/rheology"]
    # The repulsion's own stress part, repulsive: a positive pressure -trace/3 (stress < 0 on the diagonal).
    part = rheology["stress_repulsion"][()]
    assert part.shape[0] > 0 and part.shape[1] == 6, part.shape
    assert np.all(np.isfinite(part)), part
    assert np.all(part[:, 0] + part[:, 1] + part[:, 2] < 0), part[:, :3]
    assert "eta_s_repulsion" in rheology, list(rheology)
    scene = f["/scene"][()]
    text = scene.decode() if isinstance(scene, bytes) else str(scene)
    assert "repulsion" in text and "screening_length: 0.02" in text, text[:400]
print("repulsion pressure:", -(part[:, 0] + part[:, 1] + part[:, 2]).mean() / 3)
CHECK
echo "plugin_out_of_tree: OK ($(cat "$work/check.log" | tail -1); $(cat "$work/check-force.log" | tail -1))"
