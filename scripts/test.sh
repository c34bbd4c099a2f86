#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the whole test suite: installs what is missing,
# builds the release preset (warnings as errors) and runs ctest. Extra arguments go to ctest
# (e.g. `scripts/test.sh -L validation` for the long validation runs).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

"$root/scripts/ensure_dependencies.sh"
cmake --preset release -DTHICKET_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build --preset release -j "$(nproc)"
if (($# == 0)); then
  set -- -LE validation
fi
ctest --preset release -j "$(nproc)" --timeout 600 "$@"
