#!/usr/bin/env bash
# One command: install what is missing, build under AddressSanitizer + UBSan, run every test.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-debian.sh
# House style is checked first: a formatting slip fails fast.
clang-format --dry-run --Werror $(git ls-files '*.cpp' '*.h' 2>/dev/null || find app sim render tests -name '*.cpp' -o -name '*.h')
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan -j2
