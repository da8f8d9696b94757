#!/usr/bin/env bash
# The README's table "Calibrating the rig by drawing": the default smiley
# with each perturbation of the hand camera's mount, the pen's tip and the
# joints' encoders, drawn without a calibration and with one made first in
# the same run (baxter-draw run --calibrate), judged by the twin's truth:
# how far the drawing lies from where the unperturbed one lands, its
# chamfer and its coverage. Prints the table's rows; the runs' folders go to
# OUT (default out/calibration). Needs a build (tools/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/calibration}
mkdir -p "$out"
base=$(pwd)/scenarios/default.yaml
draw() {  # name, perturbation lines, extra options
  local scenario=$out/$1.yaml
  # The default scenario with its bounds left out (a perturbed run misses
  # them: that is the point) and the perturbations added.
  sed '/^bounds:/,$d' "$base" | sed "s/^name: default/name: $1/" > "$scenario"
  printf "perturbations:\n%b" "$2" >> "$scenario"
  build/bin/baxter-draw run "$scenario" --out "$out/$1" --quiet $3 > /dev/null 2>&1 || true
}
draw none "  {}\n" ""
row() {  # name, label, perturbation lines
  draw "$1" "$3" ""
  draw "$1_calibrated" "$3" "--calibrate"
  python3 - "$out/none/metrics.json" "$out/$1/metrics.json" "$out/$1_calibrated/metrics.json" "$2" <<'PY'
import json, math, sys
ref, without, with_ = (json.load(open(p)) for p in sys.argv[1:4])
def shift(m):
    s = m.get("truth_drawing_shift_mm")
    r = ref.get("truth_drawing_shift_mm")
    return "%.2f" % math.hypot(s[0] - r[0], s[1] - r[1]) if s and r and None not in s else "-"
def f(m, key, digits):
    v = m.get(key)
    return ("%.*f" % (digits, v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else "-"
print("| %s | %s → %s | %s → %s | %s → %s | %s / %s |" % (
    sys.argv[4], shift(without), shift(with_), f(without, "truth_chamfer_mm", 2), f(with_, "truth_chamfer_mm", 2),
    f(without, "truth_coverage", 3), f(with_, "truth_coverage", 3),
    f(with_, "calibration_camera_error_mm", 1) + " mm " + f(with_, "calibration_camera_error_deg", 2) + "°",
    f(with_, "calibration_pen_tip_error_across_mm", 2) + " mm"))
PY
}
row mount_small "camera mount 4/-3/6 mm, 1.5/-1/0.8°" \
  "  camera_offset_mm: [4, -3, 6]\n  camera_rotation_deg: [1.5, -1, 0.8]\n"
row mount_large "camera mount 6/-5/6 mm (9.8), 1.2/-1/1.2° (2.0)" \
  "  camera_offset_mm: [6, -5, 6]\n  camera_rotation_deg: [1.2, -1, 1.2]\n"
row pen "pen tip 3/-4 mm across the pen" "  pen_tip_offset_mm: [3, -4, 0]\n"
row pen_long "pen 5 mm longer" "  pen_tip_offset_mm: [0, 0, 5]\n"
row mount_and_pen "mount 9.8 mm, 2.0° and pen tip 5 mm" \
  "  camera_offset_mm: [6, -5, 6]\n  camera_rotation_deg: [1.2, -1, 1.2]\n  pen_tip_offset_mm: [3, -4, 0]\n"
row joints "joint encoders within 3 mrad" "  joint_offset_mrad: 3\n"
