#!/usr/bin/env bash
# Every hard case of tests/cases/hard at every fidelity preset, through the real executable. Each
# must end cleanly: exit 0 with summary status "ok" (no lost particle, finite), exit 3 with the
# blow-up message and its last good state, or exit 2 refused by `fluidbed check` naming the key.
#   tools/stress/hard_presets.sh [build/release/app/fluidbed] [OUT]   (release build; ~3 min)
# Prints one row per case and preset and exits 1 if any ended otherwise.
set -uo pipefail
cd "$(dirname "$0")/../.."
exe=${1:-build/release/app/fluidbed}
out=${2:-out/hard_presets}
mkdir -p "$out"
status=0
printf '| case | preset | exit | outcome | wall s |\n|---|---|---|---|---|\n'
for toml in tests/cases/hard/*.toml; do
  name=$(basename "$toml" .toml)
  [ "$name" = blow_up ] && continue  # the negative case: tested to blow up (ctest cli.hard.blow_up_is_reported)
  for preset in paper demo movie resolved; do
    dir="$out/${name}_$preset"
    start=$(date +%s.%N)
    "$exe" run "$toml" --out "$dir" --force --no-progress --set time.fidelity=$preset \
      >"$dir.log" 2>&1
    rc=$?
    wall=$(echo "$(date +%s.%N) - $start" | bc)
    outcome=$(python3 - "$dir" "$rc" "$dir.log" <<'PY'
import json, sys, os
d, rc, log = sys.argv[1], int(sys.argv[2]), sys.argv[3]
if rc == 2:
    text = open(log).read()
    print("refused: " + text.strip().splitlines()[-1].strip()[:90] if "problem" in text else "BAD: exit 2 without a problem")
    sys.exit(0)
try:
    s = json.load(open(os.path.join(d, "summary.json")))
except Exception as e:
    print("BAD: no summary.json"); sys.exit(0)
if rc == 0 and s.get("status") == "ok" and s.get("lost_particles") == 0 and s.get("finite"):
    print("ok")
elif rc == 3 and s.get("status") == "blow_up" and os.path.exists(os.path.join(d, "particles_last_good.csv")):
    print("blow-up reported, last good state kept")
else:
    print("BAD: exit %d, status %s" % (rc, s.get("status")))
PY
)
    case "$outcome" in BAD*) status=1 ;; esac
    printf '| %s | %s | %d | %s | %.1f |\n' "$name" "$preset" "$rc" "$outcome" "$wall"
  done
done
exit $status
