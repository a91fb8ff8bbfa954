#!/usr/bin/env bash
# Where the threads of the coupled step wait: `fluidbed bench cfd-dem` on THREADS threads under
# `perf record`, each thread's samples split into work and OpenMP waiting (libgomp), and the wall
# time the same work would take with no waiting at all.
#   tools/profile/thread_waits.sh [CASE] [DT] [STEPS] [THREADS]
# Defaults: the default bed, the paper's dt 2e-4 s, 8000 steps, 2 threads. Recording starts
# DELAY_MS after launch (default 13000: the default bed pours and settles in about 12 s here), so
# that the samples are of the measured steps; raise it for a case that settles slower.
# Needs perf (Debian: apt-get install linux-perf) and a release build (./run.sh makes one).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=$root/build/release/app/fluidbed
case_file=${1:-$root/cases/default/case.toml}
dt=${2:-2e-4}
steps=${3:-8000}
threads=${4:-2}
delay=${DELAY_MS:-13000}
command -v perf > /dev/null || { echo "thread_waits: needs perf (apt-get install linux-perf)" >&2; exit 1; }
[ -x "$exe" ] || { echo "thread_waits: no $exe; build it first (./run.sh)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
OMP_NUM_THREADS=$threads perf record -q -F 1000 -o "$work/perf.data" -D "$delay" \
  "$exe" bench cfd-dem "$case_file" --threads "$threads" --dt "$dt" --steps "$steps" \
  > "$work/bench.txt" 2> "$work/perf.log"
row=$(grep -E '^ +[0-9]' "$work/bench.txt" | tail -1)  # the measured row (a footnote may follow)
echo "$row"
perf report -q -i "$work/perf.data" --sort pid,dso --stdio 2> /dev/null > "$work/report.txt"
# Lines: "<percent>%  <tid>:fluidbed  <dso>"; libgomp samples are waiting (the spin at a barrier or
# for the next parallel region), everything else is work.
awk -v wall="$(echo "$row" | awk '{print $3}')" '
  $1 ~ /%$/ { p = $1; sub("%", "", p); split($2, a, ":"); t = a[1]; tot[t] += p; if ($3 ~ /libgomp/) wait[t] += p; all += p }
  END {
    main = ""
    for (t in tot) if (main == "" || t + 0 < main + 0) main = t  # the process id: the first thread
    for (t in tot) { work += tot[t] - wait[t]; waited += wait[t]
      printf "thread %s%s: %.1f%% of the samples, %.0f%% of its time waiting\n", t,
             t == main ? " (main)" : "", tot[t], 100 * wait[t] / tot[t] }
    printf "waiting: %.0f%% of all thread time; the same work with none: %.2f wall s per simulated s (measured %.2f, %.0f%% less)\n",
           100 * waited / all, wall * work / all, wall, 100 * waited / all
  }' "$work/report.txt"
