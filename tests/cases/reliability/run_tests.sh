#!/usr/bin/env bash
# Reliability of `fluidbed run` from the outside, as a user meets it:
#   run_tests.sh FLUIDBED WORKDIR TEST
# TEST: reference (the uninterrupted runs the others compare with), resume_1 / resume_2 (SIGKILL after gas-on and after a checkpoint, then --resume, at 1 / 2
# threads), resume_settling (SIGKILL while settling), sigint, sigterm, lock, previous_run,
# disk_full, quoting, foreign_checkpoint (another run's checkpoint in the folder; user files named
# like temporaries kept), study_folder (a study into an earlier one), study_sigint, refused_starts (nothing left), small_things (the default
# folder said, threads capped, the lid-held refusal). Each resumed or interrupted run must end byte-identical (particles_final.csv,
# gas_final.csv, diagnostics.csv, bubbles.csv, particles.pvd) to the uninterrupted run of the same
# case.
set -uo pipefail
exe=$1 work=$2 test=$3
case_file=$(cd "$(dirname "$0")" && pwd)/bed.toml
mkdir -p "$work"
fail() { echo "FAIL ($test): $*" >&2; exit 1; }

# The uninterrupted reference, once per thread count.
reference() {
  local threads=$1 dir="$work/reference_$1"
  if [ ! -f "$dir/particles_final.csv" ]; then
    rm -rf "$dir"
    "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads="$threads" \
      > "$dir.log" 2>&1 || fail "reference run failed: $(tail -3 "$dir.log")"
  fi
  echo "$dir"
}

same_as() {  # REFERENCE DIR
  for f in particles_final.csv gas_final.csv diagnostics.csv bubbles.csv vtk/particles.pvd; do
    cmp -s "$1/$f" "$2/$f" || fail "$f differs from the uninterrupted run"
  done
  grep -q '"status": "ok"' "$2/summary.json" || fail "summary.json does not say ok"
}

# Waits (up to 120 s) until the file pattern exists.
wait_for() {
  for _ in $(seq 1200); do compgen -G "$1" > /dev/null && return 0; sleep 0.1; done
  fail "timed out waiting for $1"
}

kill_and_resume() {  # THREADS WAIT_PATTERN
  local threads=$1 ref dir="$work/$test"
  ref=$(reference "$threads")
  rm -rf "$dir"
  "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads="$threads" \
    > "$dir.log" 2>&1 &
  local pid=$!
  wait_for "$dir/$2"
  kill -KILL $pid
  wait $pid 2> /dev/null
  "$exe" run --resume "$dir" --no-progress > "$dir.resume.log" 2>&1 ||
    fail "resume failed: $(tail -3 "$dir.resume.log")"
  same_as "$ref" "$dir"
}

interrupt() {  # SIGNAL EXPECTED_EXIT
  local ref dir="$work/$test"
  ref=$(reference 1)
  rm -rf "$dir"
  "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 > "$dir.log" 2>&1 &
  local pid=$!
  wait_for "$dir/checkpoint/state_*.fbck"
  kill -"$1" $pid
  wait $pid
  local rc=$?
  [ "$rc" = "$2" ] || fail "exit code $rc after SIG$1, expected $2: $(tail -3 "$dir.log")"
  grep -q '"status": "interrupted"' "$dir/summary.json" || fail "summary.json does not say interrupted"
  grep -q "continue it with: fluidbed run --resume" "$dir.log" || fail "no hint to resume"
  compgen -G "$dir/frames/*.tmp*" > /dev/null && fail "a partial frame was left"
  "$exe" run --resume "$dir" --no-progress > "$dir.resume.log" 2>&1 ||
    fail "resume failed: $(tail -3 "$dir.resume.log")"
  same_as "$ref" "$dir"
}

case "$test" in
  reference) reference 1 > /dev/null; reference 2 > /dev/null ;;
  resume_1) kill_and_resume 1 "checkpoint/state_*.fbck" ;;
  resume_2) kill_and_resume 2 "checkpoint/state_*.fbck" ;;
  resume_settling)  # killed before the bed has settled: no checkpoint yet, --resume starts again
    ref=$(reference 1); dir="$work/$test"; rm -rf "$dir"
    "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 > "$dir.log" 2>&1 &
    pid=$!
    for _ in $(seq 600); do grep -q "^fill,nan,0.05" "$dir/diagnostics.csv" 2> /dev/null && break; sleep 0.05; done
    kill -KILL $pid; wait $pid 2> /dev/null
    [ -e "$dir/particles_settled.csv" ] && fail "the bed had settled before the kill; kill earlier"
    "$exe" run --resume "$dir" --no-progress > "$dir.resume.log" 2>&1 ||
      fail "resume failed: $(tail -3 "$dir.resume.log")"
    grep -q "no checkpoint in .*: the run starts again" "$dir.resume.log" || fail "no word of the restart"
    same_as "$ref" "$dir" ;;
  sigint) interrupt INT 130 ;;
  sigterm) interrupt TERM 143 ;;
  lock)
    dir="$work/lock"; rm -rf "$dir"
    "$exe" run "$case_file" --out "$dir" --no-progress > "$dir.log" 2>&1 &
    pid=$!
    wait_for "$dir/diagnostics.csv"
    "$exe" run "$case_file" --out "$dir" --no-progress --force > "$dir.second.log" 2>&1
    rc=$?
    kill -KILL $pid; wait $pid 2> /dev/null
    [ "$rc" = 4 ] || fail "a second run into a folder in use exited $rc, expected 4"
    grep -q "another fluidbed run is writing here (pid $pid)" "$dir.second.log" ||
      fail "the refusal does not name the other run: $(cat "$dir.second.log")"
    ;;
  previous_run)
    # One thread here and in disk_full: beside another test under ctest -j2, OpenMP's spinning
    # threads made these short runs take 12-30 s instead of 2.
    dir="$work/previous"; rm -rf "$dir"; mkdir -p "$dir"
    echo "my notes" > "$dir/notes.txt"
    "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 \
      --set time.end=0.02 --set output.frame_every=0 --set output.vtk_every=0 > /dev/null 2>&1 ||
      fail "first run failed"
    "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 \
      --set time.end=0.02 > "$dir.log" 2>&1
    rc=$?
    [ "$rc" = 1 ] || fail "a run into a folder with a previous run exited $rc, expected 1"
    grep -q "holds a previous run" "$dir.log" || fail "no reason given: $(cat "$dir.log")"
    [ -f "$dir/summary.json" ] || fail "the refused run touched the previous one"
    "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 \
      --set time.end=0.02 --force --set output.frame_every=0 --set output.vtk_every=0 \
      > "$dir.log" 2>&1 || fail "--force failed"
    grep -q "moved the previous run in .* into .*previous_run_1" "$dir.log" || fail "no word of the move"
    [ -f "$dir/previous_run_1/summary.json" ] || fail "the previous run was not kept"
    [ "$(cat "$dir/notes.txt")" = "my notes" ] || fail "a user file was touched"
    ;;
  disk_full)
    # Files may not grow past 128 kB (ulimit -f 128, bash's blocks of 1 kB; SIGXFSZ ignored, so
    # writes fail with EFBIG): diagnostics.csv, a row every step, outgrows it first.
    dir="$work/full"; rm -rf "$dir"
    ( trap '' XFSZ; ulimit -f 128
      exec "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 \
        --set output.every=0.0002 \
        --set output.checkpoint_every=0 --set output.frame_every=0 --set output.vtk_every=0 \
      ) > "$dir.log" 2>&1
    rc=$?
    [ "$rc" = 4 ] || fail "a failed write exited $rc, expected 4: $(tail -3 "$dir.log")"
    grep -q "diagnostics.csv: write failed" "$dir.log" || fail "the path is not named: $(tail -3 "$dir.log")"
    grep -q '"status": "io_error"' "$dir/summary.json" || fail "summary.json does not say io_error"
    compgen -G "$dir/*.tmp" > /dev/null && fail "a temporary file was left"
    compgen -G "$dir/checkpoint/*.tmp" > /dev/null && fail "a temporary checkpoint was left"
    tail -c 1 "$dir/diagnostics.csv" | od -c | grep -q '\\n' || fail "diagnostics.csv ends in a cut row"
    ;;
  quoting)
    dir="$work/it's a \"run\" \$(touch pwned); x"; rm -rf "$dir"
    (cd "$work" && "$exe" run "$case_file" --out "$dir" --no-progress --set time.end=0.06) \
      > "$work/quoting.log" 2>&1 || fail "run failed: $(tail -3 "$work/quoting.log")"
    [ -f "$dir/movie.mp4" ] || command -v ffmpeg > /dev/null && [ ! -f "$dir/movie.mp4" ] &&
      fail "no movie in a folder named with quotes"
    [ -e "$work/pwned" ] && fail "a command in the folder name ran"
    ;;
  foreign_checkpoint)
    # A checkpoint of another run (another case) dropped into a run folder is not resumed: the
    # folder's own run continues, byte-identical to the uninterrupted one.
    ref=$(reference 1); dir="$work/$test"; other="$work/$test.other"; rm -rf "$dir" "$other"
    "$exe" run "$case_file" --out "$other" --no-progress --set numerics.threads=1 \
      --set column.angle_deg=10 --set time.end=0.3 > "$other.log" 2>&1 ||
      fail "the other run failed: $(tail -3 "$other.log")"
    "$exe" run "$case_file" --out "$dir" --no-progress --set numerics.threads=1 > "$dir.log" 2>&1 &
    pid=$!
    wait_for "$dir/checkpoint/state_*.fbck"
    kill -KILL $pid; wait $pid 2> /dev/null
    newest=$(ls "$other"/checkpoint/state_*.fbck | sort | tail -1)
    cp "$newest" "$dir/checkpoint/state_999999999999.fbck"
    echo "mine" > "$dir/notes.tmp"; mkdir -p "$dir/my"; echo "mine" > "$dir/my/a.tmp.py"
    "$exe" run --resume "$dir" --no-progress > "$dir.resume.log" 2>&1 ||
      fail "resume failed: $(tail -3 "$dir.resume.log")"
    grep -q "state_999999999999.fbck: the checkpoint of another run" "$dir.resume.log" ||
      fail "the foreign checkpoint was not named: $(head -5 "$dir.resume.log")"
    [ "$(cat "$dir/notes.tmp")" = mine ] && [ "$(cat "$dir/my/a.tmp.py")" = mine ] ||
      fail "resume deleted a user's file"
    same_as "$ref" "$dir" ;;
  study_folder)
    # A study into a folder holding an earlier study is refused; --force moves the earlier aside.
    quick=$(cd "$(dirname "$0")/../../.." && pwd)/cases/umf_quick/case.toml
    dir="$work/study"; rm -rf "$dir"
    args=(experiment umf "$quick" --quick --angles 30 --no-progress --set numerics.threads=1)
    "$exe" "${args[@]}" --out "$dir" > "$dir.log" 2>&1 || fail "the first study failed"
    cp "$dir/report.md" "$work/study_first_report.md"
    "$exe" "${args[@]}" --out "$dir" > "$dir.second.log" 2>&1
    rc=$?
    [ "$rc" = 1 ] || fail "a study into an earlier one exited $rc, expected 1"
    grep -q "holds a previous study" "$dir.second.log" || fail "no reason: $(cat "$dir.second.log")"
    cmp -s "$dir/report.md" "$work/study_first_report.md" || fail "the refused study touched the earlier"
    [ -e "$dir/.fluidbed.lock" ] && fail "the refused study left its lock"
    "$exe" "${args[@]}" --out "$dir" --force > "$dir.force.log" 2>&1 || fail "--force failed"
    cmp -s "$dir/previous_run_1/report.md" "$work/study_first_report.md" ||
      fail "the earlier study was not kept in previous_run_1"
    ;;
  study_sigint)
    # A study stopped by SIGINT exits 130 with a word on what to do, and leaves no lock.
    quick=$(cd "$(dirname "$0")/../../.." && pwd)/cases/umf_quick/case.toml
    dir="$work/study_sigint"; rm -rf "$dir"
    "$exe" experiment umf "$quick" --quick --angles 0,30 --no-progress --out "$dir" \
      > "$dir.log" 2>&1 &
    pid=$!
    wait_for "$dir/.fluidbed.lock"
    sleep 1
    kill -INT $pid
    wait $pid
    rc=$?
    [ "$rc" = 130 ] || fail "a study stopped by SIGINT exited $rc, expected 130: $(tail -3 "$dir.log")"
    grep -q "umf: interrupted (signal 2)" "$dir.log" || fail "no word of the stop: $(tail -3 "$dir.log")"
    [ -e "$dir/.fluidbed.lock" ] && fail "the stopped study left its lock"
    ;;
  refused_starts)
    # Refused starts leave nothing: no folder for a mistyped --resume, no lock; / is refused.
    "$exe" run --resume "$work/no_such_run" --no-progress > "$work/typo.log" 2>&1
    rc=$?
    [ "$rc" = 1 ] || fail "--resume of a missing folder exited $rc, expected 1"
    [ -e "$work/no_such_run" ] && fail "--resume created the mistyped folder"
    grep -q "no such folder to resume" "$work/typo.log" || fail "no reason: $(cat "$work/typo.log")"
    "$exe" run "$case_file" --out / --no-progress > "$work/root.log" 2>&1
    rc=$?
    [ "$rc" = 1 ] || fail "--out / exited $rc, expected 1"
    grep -q "is the root folder" "$work/root.log" || fail "no reason: $(cat "$work/root.log")"
    [ -e /.fluidbed.lock ] && fail "a lock was left in /"
    ref=$(reference 1)
    "$exe" run "$case_file" --out "$ref" --no-progress > "$work/held.log" 2>&1
    [ -e "$ref/.fluidbed.lock" ] && fail "a run refused for a previous run left its lock"
    ;;
  small_things)
    # What a new user meets: a run without --out says where it writes; more threads than cores
    # are capped with a word (1024 on 2 cores sat 190 s before a SIGTERM ended it); check refuses
    # cases/demo at 7.5 m/s, which blew up 0.3 s after gas-on (the lid-held plug).
    dir="$work/small"; rm -rf "$dir"; mkdir -p "$dir"
    (cd "$dir" && timeout 120 "$exe" run "$case_file" --no-progress --set numerics.threads=1024 \
      --set time.end=0.04) > "$dir.log" 2>&1 || fail "the run failed: $(tail -3 "$dir.log")"
    grep -q "writing into $dir/out (the default; --out DIR chooses another folder)" "$dir.log" ||
      fail "the default folder was not said: $(head -3 "$dir.log")"
    [ -f "$dir/out/summary.json" ] || fail "no run in ./out"
    cores=$(nproc)
    grep -q "numerics.threads: 1024 threads on $cores cores; the run uses $cores" "$dir.log" ||
      fail "no word of the thread cap: $(head -3 "$dir.log")"
    demo=$(cd "$(dirname "$0")/../../.." && pwd)/cases/demo/case.toml
    "$exe" check "$demo" --set inlet.velocity=7.5 > "$dir.demo.log" 2>&1
    rc=$?
    [ "$rc" = 2 ] || fail "check of cases/demo at 7.5 m/s exited $rc, expected 2"
    grep -q "inlet.velocity: a bed the gas holds against the lid" "$dir.demo.log" ||
      fail "no reason: $(tail -3 "$dir.demo.log")"
    "$exe" check "$demo" --set inlet.velocity=6.0 > /dev/null 2>&1 || fail "6 m/s refused"
    ;;
  *) fail "unknown test" ;;
esac
echo "ok: $test"
