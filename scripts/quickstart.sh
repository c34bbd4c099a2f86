#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a finished run: installs what is missing,
# builds the release preset and runs configs/quickstart.yaml.
#   scripts/quickstart.sh [extra `thicket run` options, e.g. --set run.strain=2]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/scripts/ensure_dependencies.sh"
cmake --preset release >/dev/null
cmake --build --preset release --target thicket -j "$(nproc)"

mkdir -p "$root/build/quickstart"
output="$root/build/quickstart/quickstart.h5"
summary="$root/build/quickstart/summary.yaml"
"$root/build/release/bin/thicket" run "$root/configs/quickstart.yaml" -o "$output" --overwrite \
  --summary "$summary" "$@"
echo "summary (YAML): $summary"
