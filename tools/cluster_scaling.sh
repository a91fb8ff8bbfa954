#!/bin/bash
# Wall times of `experiment umf` on cases/umf_quick at 4 angles: one core, one process with 2 jobs,
# mpirun -np 2 and -np 4 (docs/cluster.md, "Measured here"); then checks the results are equal.
# Run from the repository root after a release build.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
B=./build/release/app/fluidbed
C="./cases/umf_quick/case.toml --angles 0,10,20,30"
for q in "--quick" ""; do
  t0=$(date +%s.%N); $B experiment umf $C $q --jobs 1 --set numerics.threads=1 --out /tmp/sc_1 --no-progress >/dev/null 2>&1; t1=$(date +%s.%N)
  echo "sweep${q:- full} serial jobs1 threads1: $(echo "$t1-$t0"|bc) s"
  t0=$(date +%s.%N); $B experiment umf $C $q --jobs 2 --out /tmp/sc_j2 --no-progress >/dev/null 2>&1; t1=$(date +%s.%N)
  echo "sweep${q:- full} serial jobs2: $(echo "$t1-$t0"|bc) s"
  for np in 2 4; do
    t0=$(date +%s.%N); mpirun --oversubscribe -np $np $B experiment umf $C $q --out /tmp/sc_np$np --no-progress >/dev/null 2>&1; t1=$(date +%s.%N)
    echo "sweep${q:- full} mpirun np$np: $(echo "$t1-$t0"|bc) s"
  done
  for d in sc_j2 sc_np2 sc_np4; do ./build/release/tests/results_equal /tmp/sc_1/results.json /tmp/$d/results.json | tail -1; done
done
