#!/usr/bin/env bash
# One command: install what is missing, build under AddressSanitizer + UBSan, run every test; then
# the threaded parts (the UI's simulation thread, the output worker's queue, child processes) under
# ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-debian.sh
# House style is checked first: a formatting slip fails fast.
clang-format --dry-run --Werror $(git ls-files '*.cpp' '*.h' 2>/dev/null || find app sim render tests -name '*.cpp' -o -name '*.h')
# ... and so are the layers: no include cycle (file, module, folder), nothing included upwards.
python3 scripts/check_include_cycles.py
# ... and the sizes: no source file over 700 lines, no function over 150 (data tables aside).
python3 scripts/check_sizes.py
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan -j2
# ThreadSanitizer: only the app tests (the runner and UI threads), built in their own tree.
cmake --preset tsan >/dev/null
cmake --build --preset tsan --target test_app
ctest --preset tsan -j2 -R "^(RunnerTest|PanelTest|UiRunCase|ProcessTest|FindProgram|CommandLine)\."
