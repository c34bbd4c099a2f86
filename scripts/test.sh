#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the whole test suite (what CI runs): installs
# what is missing, then runs three suites in turn, each configured, built and tested here:
#   release  the release preset (warnings as errors), ctest -LE validation: every default test;
#   asan     the asan preset (gcc, AddressSanitizer + UndefinedBehaviorSanitizer, leaks on), the
#            unit tests of every library (labels framework physics graphs analysis observers
#            app: 3 min; the cli and stability runs, 14 min under the sanitizers, are left to
#            the release suite);
#   fuzz     the fuzz preset (clang-14 + libFuzzer, fuzz/): each fuzz target over its seed
#            corpus, then THICKET_FUZZ_SHORT_SECONDS (default 20) s of mutations.
# docs/fuzzing.md says more. Choose suites with THICKET_TEST_SUITES, e.g.
#   THICKET_TEST_SUITES=release scripts/test.sh     # the release suite alone, quickly
#   THICKET_TEST_SUITES="asan fuzz" scripts/test.sh
# Extra arguments replace the release suite's ctest filter and, unless THICKET_TEST_SUITES says
# otherwise, run the release suite alone (e.g. `scripts/test.sh -L validation` for the long
# validation runs).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

if (($# == 0)); then
  suites=${THICKET_TEST_SUITES:-release asan fuzz}
  set -- -LE validation
else
  suites=${THICKET_TEST_SUITES:-release}
fi
jobs=$(nproc)

"$root/scripts/ensure_dependencies.sh"
for suite in $suites; do
  start=$SECONDS
  echo "thicket: === suite $suite ===" >&2
  case $suite in
    release)
      cmake --preset release -DTHICKET_WARNINGS_AS_ERRORS=ON >/dev/null
      cmake --build --preset release -j "$jobs"
      ctest --preset release -j "$jobs" --timeout 600 "$@"
      ;;
    asan)
      cmake --preset asan >/dev/null
      cmake --build --preset asan -j "$jobs"
      ctest --preset asan -j "$jobs" --timeout 900 -L '^(framework|physics|graphs|analysis|observers|app)$'
      ;;
    fuzz)
      cmake --preset fuzz -DTHICKET_WARNINGS_AS_ERRORS=ON \
            -DTHICKET_FUZZ_SHORT_SECONDS="${THICKET_FUZZ_SHORT_SECONDS:-20}" >/dev/null
      cmake --build --preset fuzz -j "$jobs"
      ctest --preset fuzz -j "$jobs"
      ;;
    *)
      echo "thicket: unknown suite '$suite' in THICKET_TEST_SUITES (release, asan, fuzz)" >&2
      exit 2
      ;;
  esac
  echo "thicket: suite $suite passed in $((SECONDS - start)) s" >&2
done
