#!/usr/bin/env bash
# Hertz-Mindlin through the command line, as a user sets up an impact: a particle CSV with the
# bodies on collision courses, `fluidbed run impact.toml --from FILE`, and the velocities of
# particles_final.csv against theory (docs/model.md section 2.7):
#   run_tests.sh FLUIDBED WORKDIR TEST
# TEST: head_on (two spheres at 0.3 and 3 m/s: the restitution 0.5 at both speeds, within 0.01,
# the first-order dashpot error at <= t_c/130), linear_differs (the same file on the linear law
# with the paper's spring: both return e, and the Hertz pair, whose contact is shorter, ends
# further apart: the key switches the law), sliding (a sphere striking the floor at 3 m/s along it, 1 m/s into it: it slides
# throughout, v_t' = v_t - mu (1 + e) v_n and R w' = 2.5 mu (1 + e) v_n, within 1% of the impulse).
set -uo pipefail
exe=$1 work=$2 test=$3
case_file=$(cd "$(dirname "$0")" && pwd)/impact.toml
mkdir -p "$work"
fail() { echo "FAIL ($test): $*" >&2; exit 1; }
header='id,group,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],wx [rad/s],wy [rad/s],wz [rad/s],radius [m]'

# run NAME CSV [--set ...]: runs the case from CSV into $work/NAME.
run() {
  local name=$1 csv=$2
  shift 2
  rm -rf "${work:?}/$name"
  "$exe" run "$case_file" --from "$csv" --out "$work/$name" --no-progress "$@" \
    > "$work/$name.log" 2>&1 || fail "$name: the run failed: $(tail -3 "$work/$name.log")"
  [ -f "$work/$name/particles_final.csv" ] || fail "$name: no particles_final.csv"
}

# column ID COLUMN DIR: that column of particle ID in DIR/particles_final.csv.
column() {
  awk -F, -v id="$1" -v c="$2" 'NR > 1 && $1 == id { print $c }' "$3/particles_final.csv"
}

# near GOT WANT TOL WHAT
near() {
  awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= t) }' ||
    fail "$4: got $1, expected $2 within $3"
  echo "$4: $1 (expected $2 +- $3)"
}

# head_on_file SPEED: two spheres 0.7 mm apart at y = 0.07 m closing at SPEED m/s.
head_on_file() {
  local v=$1 file="$work/head_on_$1.csv"
  {
    echo "$header"
    awk -v v="$v" 'BEGIN {
      printf "0,0,0.01,%.9f,0.05,0,%.9f,0,0,0,0,0.002\n", 0.07 - 0.00235, 0.5 * v
      printf "1,1,0.01,%.9f,0.05,0,%.9f,0,0,0,0,0.002\n", 0.07 + 0.00235, -0.5 * v }'
  } > "$file"
  echo "$file"
}

restitution_of() {  # DIR SPEED: relative speed after / before
  local a b
  a=$(column 0 7 "$1") b=$(column 1 7 "$1")
  awk -v a="$a" -v b="$b" -v v="$2" 'BEGIN { printf "%.5f", (b - a) / v }'
}

case "$test" in
  head_on)
    for v in 0.3 3; do
      run "head_on_$v" "$(head_on_file "$v")"
      near "$(restitution_of "$work/head_on_$v" "$v")" 0.5 0.01 "restitution at $v m/s"
    done
    ;;
  linear_differs)
    # The linear law with the paper's spring (800 N/m) and the same e, unclamped (its dashpot is
    # exact so): e again, so both laws hit their input; what differs is the contact time, and with
    # it how far the pair has moved apart at the end.
    run linear_head_on "$(head_on_file 1)" --set 'contact.model="linear"' \
      --set contact.stiffness=800 --set contact.clamp_normal=false
    near "$(restitution_of "$work/linear_head_on" 1)" 0.5 0.02 "linear restitution at 1 m/s"
    run hertz_head_on "$(head_on_file 1)"
    local_gap() { awk -v a="$(column 0 4 "$1")" -v b="$(column 1 4 "$1")" 'BEGIN { printf "%.7f", b - a }'; }
    lin=$(local_gap "$work/linear_head_on") hz=$(local_gap "$work/hertz_head_on")
    # Both leave at 0.5 m/s; Hertz's contact (4.2e-4 s) is shorter than the linear one
    # (7.5e-4 s), so at t = 4 ms its pair is further apart, by about 0.5 m/s x 3.3e-4 s = 1.6e-4
    # m (measured 1.55e-4).
    awk -v l="$lin" -v h="$hz" 'BEGIN { exit !(h > l + 5e-5) }' ||
      fail "the Hertz pair (gap $hz m) is not further apart than the linear one ($lin m)"
    echo "gap after 4 ms: hertz $hz m, linear $lin m"
    ;;
  sliding)
    file="$work/sliding.csv"
    { echo "$header"; echo "0,0,0.01,0.03,0.002002,0,3,-1,0,0,0,0.002"; } > "$file"
    run sliding "$file" --set particles.count=1
    vy=$(column 0 7 "$work/sliding") wx=$(column 0 9 "$work/sliding")
    # mu (1 + e) v_n = 0.45 m/s; gravity adds g t_c = 4e-3 m/s to v_n during the contact (0.4%).
    near "$vy" 2.55 0.0045 "v_t after (m/s)"
    near "$(awk -v w="$wx" 'BEGIN { printf "%.5f", -0.002 * w }')" 1.125 0.0113 "R w' after (m/s)"
    ;;
  *) fail "unknown test" ;;
esac
