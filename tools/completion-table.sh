#!/usr/bin/env bash
# The README's table "Completing a drawing": the house at 0.1 m/s (twice
# the thesis's speed) with each controller, and with the impedance
# controller on a sheet believed 30 mm high without the landing hold,
# each with two completion passes (session.completion.passes 2), judged by
# the twin's truth before the first pass and after the last. Prints the
# table's rows; the runs' folders go to OUT (default out/completion).
# Needs a build (tools/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/completion}
mkdir -p "$out"
image=$(pwd)/tests/fixtures/images/house.png
row() {  # name, label, controller, extra planning lines, extra session lines
  local scenario=$out/$1.yaml
  printf "name: %s\nseed: 1\ninput: {kind: image, path: %s, size_mm: 200}\nplanning:\n  max_speed: 0.1\n%b" \
    "$1" "$image" "$4" > "$scenario"
  printf "controller: {type: %s}\nsession:\n  completion: {passes: 2}\n%b" "$3" "$5" >> "$scenario"
  build/bin/baxter-draw run "$scenario" --out "$out/$1" --quiet > /dev/null 2>&1 || true
  python3 - "$out/$1/metrics.json" "$2" "$3" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
def f(key, digits=3):
    v = m.get(key)
    return ("%.*f" % (digits, v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else "-"
print("| " + " | ".join(sys.argv[2:4] + [
    f("first_pass_truth_coverage") + " → " + f("truth_coverage"),
    f("first_pass_coverage") + " → " + f("coverage"),
    f("first_pass_truth_extra_length_mm", 0) + " → " + f("truth_extra_length_mm", 0),
    f("completion_passes", 0), f("completion_strokes", 0), f("completion_length_mm", 0),
    f("completion_remaining_mm", 1), f("completion_time_s", 0)]) + " |")
PY
}
for controller in position velocity torque impedance; do
  row "house_fast_$controller" "house at 0.1 m/s" "$controller" "" ""
done
row house_fast_believed_high "house at 0.1 m/s, believed 30 mm high, no landing hold" impedance \
  "  landing_timeout: 0\n" "  sheet_estimate: {method: visual, believed_offset_mm: [0, 0, -30]}\n"
