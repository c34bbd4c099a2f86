#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the seed paper's figures and tables
# (docs/reproduction.md): installs what is missing, builds the release preset, runs the sweep
# (resumable: run the same command again after a crash or a kill) and draws the figures.
#   scripts/reproduce_paper.sh [small|full]    (JOBS=N runs N points at once; default: the cores)
# small: configs/paper-small (500 spheres, 75 points; docs/reproduction.md has the measured cost);
# full:  configs/paper (1872 spheres, 159 points; many hours: see docs/reproduction.md).
# The figures go to configs/paper[-small]/results/figures/, the points as data to results/data/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
set_name=${1:-small}
case "$set_name" in
  small) folder=configs/paper-small ;;
  full) folder=configs/paper ;;
  *) echo "usage: [JOBS=N] scripts/reproduce_paper.sh [small|full]" >&2; exit 1 ;;
esac

"$root/scripts/ensure_dependencies.sh"
cmake --preset release >/dev/null
cmake --build --preset release --target thicket -j "$(nproc)"

status=0
"$root/build/release/bin/thicket" sweep "$folder/sweep.yaml" --jobs "${JOBS:-$(nproc)}" || status=$?
if ((status == 1)); then exit 1; fi  # a mistake found before anything ran
# Points that failed (exit 2) are listed in the index; the figures use the complete ones.
# --export: the points as data (summaries and P(theta) means, no HDF5) in results/data/, which
# is what docs/reproduction/data/ holds for the committed figures.
/usr/bin/python3 "$root/scripts/paper_figures.py" "$folder/results/index.yaml" \
  --thicket "$root/build/release/bin/thicket" --export "$folder/results/data" || status=$?
exit "$status"
