#!/usr/bin/env bash
# Soak test of checkpoint + resume: one run of CASE killed with SIGKILL at KILLS random moments and
# resumed each time, against the same run uninterrupted; both must end byte-identical.
#   tools/soak/soak.sh [CASE] [END_S] [CHECKPOINT_EVERY_S] [KILLS] [WORK]
# Defaults: the default bed, time.end 110 s of simulated time, checkpoints every 10 s, 5 kills, work
# folder /tmp/fluidbed-soak. Measured 2026-12-24 on the 2 m default bed at the paper's dt, with a
# fuzzer on the other core: 3230 s wall uninterrupted, 3842 s killed and resumed (1 h 52 min in all).
# Frames and ParaView files are off (the run's own tests cover their continuation).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=$root/build/release/app/fluidbed
case_file=${1:-$root/cases/default/case.toml}
end=${2:-110}
every=${3:-10}
kills=${4:-5}
work=${5:-/tmp/fluidbed-soak}
sets=(--set time.end="$end" --set output.checkpoint_every="$every" --set output.frame_every=0
      --set output.vtk_every=0 --set numerics.threads=1)
# SOAK_REUSE=1 keeps the uninterrupted run of an earlier call with the same arguments.
if [ "${SOAK_REUSE:-0}" = 1 ] && [ -f "$work/whole/particles_final.csv" ] && [ -f "$work/whole.seconds" ]; then
  rm -rf "$work/killed" "$work"/resume_*.log
  whole=$(cat "$work/whole.seconds")
else
  rm -rf "$work" && mkdir -p "$work"
  t0=$(date +%s)
  "$exe" run "$case_file" --out "$work/whole" --no-progress "${sets[@]}" > "$work/whole.log" 2>&1
  whole=$(( $(date +%s) - t0 ))
  echo "$whole" > "$work/whole.seconds"
fi
start=$(date +%s)
echo "uninterrupted: ${whole} s wall"

# Kill moments: after each new checkpoint, at a random moment within the next stretch of the run,
# so that every kill loses work and every resume goes on from a checkpoint.
newest() { (ls "$work/killed/checkpoint" 2> /dev/null || true) | tail -1; }
"$exe" run "$case_file" --out "$work/killed" --no-progress "${sets[@]}" > "$work/killed.log" 2>&1 &
pid=$!
seen=""
killed=0
for k in $(seq "$kills"); do
  while kill -0 $pid 2> /dev/null && [ "$(newest)" = "$seen" ]; do sleep 0.2; done
  kill -0 $pid 2> /dev/null || { echo "the run ended before kill $k"; break; }
  seen=$(newest)
  wait_s=$(( RANDOM % (whole / (kills + 2) + 1) ))
  sleep "$wait_s"
  kill -0 $pid 2> /dev/null || { echo "the run ended before kill $k"; break; }
  kill -KILL $pid; wait $pid 2> /dev/null || true
  killed=$k
  echo "kill $k ${wait_s} s after checkpoint $seen (newest now: $(newest))"
  "$exe" run --resume "$work/killed" --no-progress > "$work/resume_$k.log" 2>&1 &
  pid=$!
done
wait $pid || { echo "the last run failed"; exit 1; }
for f in particles_final.csv gas_final.csv diagnostics.csv; do
  if cmp -s "$work/whole/$f" "$work/killed/$f"; then echo "$f: identical"; else echo "$f: DIFFERS"; exit 1; fi
done
echo "soak passed: $killed kills, the killed and resumed run took $(( $(date +%s) - start )) s wall"
