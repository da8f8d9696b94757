#!/usr/bin/env bash
# The README's table "The sheet by camera and by touch": the default smiley
# with each perturbation of the sheet's estimate, drawn by the impedance and
# the position controller with the camera's estimate alone (visual) and with
# the touched plane (visual_then_touch), judged by the twin's truth. Prints
# the table's rows; the runs' folders go to OUT (default out/sheet-estimate).
# Needs a build (tools/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sheet-estimate}
mkdir -p "$out"
declare -A twin session label
label[none]="none"; twin[none]=""; session[none]=""
label[high]="believed 30 mm high"; twin[high]=""; session[high]="    believed_offset_mm: [0, 0, -30]\n"
label[low]="believed 3 mm low"; twin[low]=""; session[low]="    believed_offset_mm: [0, 0, 3]\n"
label[tilt]="believed tilted 2°"; twin[tilt]=""; session[tilt]="    believed_rotation_deg: [2, 0, 0]\n"
label[mount]="camera mount 4/-3/6 mm, 1.5/-1/0.8°"
twin[mount]="  camera_offset_mm: [4, -3, 6]\n  camera_rotation_deg: [1.5, -1, 0.8]\n"; session[mount]=""
for case in none high low tilt mount; do
  for controller in impedance position; do
    for method in visual visual_then_touch; do
      name=${case}_${controller}_${method}
      scenario=$out/$name.yaml
      sed "s/type: impedance/type: $controller/" scenarios/default.yaml > "$scenario"
      printf "session:\n  sheet_estimate:\n    method: $method\n${session[$case]}" >> "$scenario"
      if [ -n "${twin[$case]}" ]; then printf "perturbations:\n${twin[$case]}" >> "$scenario"; fi
      # A run that misses the default's bounds (the impedance controller's) still gives its figures.
      build/bin/baxter-draw run "$scenario" --out "$out/$name" --quiet > /dev/null 2>&1 || true
      python3 - "$out/$name/metrics.json" "${label[$case]}" "$controller" "$method" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
def f(key, digits=2):
    v = m.get(key)
    return ("%.*f" % (digits, v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else "-"
print("| " + " | ".join(sys.argv[2:5] + [f("plane_height_offset_mm"), f("plane_normal_error_deg"),
      f("truth_coverage", 3), f("truth_chamfer_mm"), f("max_pen_force_n", 1)]) + " |")
PY
    done
  done
done
