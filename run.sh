#!/usr/bin/env bash
# One command: install what is missing, build the release preset, run the default case headless.
# Extra arguments go to `fluidbed run` (e.g. ./run.sh --set column.angle_deg=0).
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup-debian.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/app/fluidbed run cases/default/case.toml --out out/default "$@"
