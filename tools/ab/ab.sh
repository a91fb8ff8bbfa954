#!/bin/bash
# A/B speed of sim/ at two git revisions, in one process, both orders of set-up:
#   tools/ab/ab.sh REV_B [REV_A] [CASE] [DT]
# A is REV_A (default: the working tree), B is REV_B. Each side is sim/ compiled with its own
# namespace (-Dsim=simA / simB), one thread, slices of 150 steps at DT (default 7.5e-5 s).
# The bed set up second may run faster (it measured 12-20% before make_state moved large arrays to
# the heap), so both orders run and the geometric mean of their B/A ratios is printed.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
rev_b=${1:?usage: ab.sh REV_B [REV_A] [CASE] [DT]}
rev_a=${2:-}
case_file=${3:-$root/cases/default/case.toml}
dt=${4:-7.5e-5}
work=$(mktemp -d /tmp/fluidbed-ab.XXXXXX)
trap 'git -C "$root" worktree remove --force "$work/b" >/dev/null 2>&1 || true; \
      [ -n "$rev_a" ] && git -C "$root" worktree remove --force "$work/a" >/dev/null 2>&1; \
      rm -rf "$work"' EXIT
git -C "$root" worktree add -q --detach "$work/b" "$rev_b"
src_a=$root
if [ -n "$rev_a" ]; then git -C "$root" worktree add -q --detach "$work/a" "$rev_a"; src_a=$work/a; fi
flags="-O3 -DNDEBUG -fopenmp -fno-math-errno -fno-trapping-math -ffp-contract=fast -march=native -std=c++20 -isystem /usr/include/eigen3"
build() {  # side source-dir
  local side=$1 src=$2 out=$work/obj_$1
  mkdir -p "$out"
  (cd "$src" && ls sim/*.cpp sim/*/*.cpp) | while read -r f; do
    echo "c++ $flags -I$src -Dsim=sim$side -DSIDE=$side -c $src/$f -o $out/$(echo "$f" | tr / _).o"
  done > "$work/cmds_$side"
  echo "c++ $flags -I$src -Dsim=sim$side -DSIDE=$side -c $root/tools/ab/side.cpp -o $out/side.o" >> "$work/cmds_$side"
  xargs -P "$(nproc)" -I{} sh -c "{}" < "$work/cmds_$side"
}
build A "$src_a"
build B "$work/b"
c++ -O2 -fopenmp "$root/tools/ab/main.cpp" "$work"/obj_A/*.o "$work"/obj_B/*.o -ltomlplusplus -o "$work/ab"
r1=$("$work/ab" "$case_file" 24 150 "$dt" | tee /dev/stderr | sed -E 's/.*median ([0-9.]+)$/\1/')
r2=$("$work/ab" "$case_file" 24 150 "$dt" swap | tee /dev/stderr | sed -E 's/.*median ([0-9.]+)$/\1/')
python3 -c "import math; print('B/A (median, both orders): %.3f' % math.sqrt($r1 * $r2))"
