#!/usr/bin/env bash
# The README's table "Every perturbation, without and with its correction":
# the default smiley (the fast house for the completion) with each
# perturbation the scenario format can express, drawn once without the
# correction that answers it and once with it, judged by the twin's truth
# ("off its place": how far the true ink's shift lies from the unperturbed
# drawing's) and by the hand camera. Prints the table's rows; the runs'
# folders go to OUT (default out/perturbations). Needs a build
# (tools/build.sh); about three minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/perturbations}
mkdir -p "$out"
base=$(pwd)/scenarios/default.yaml
house=$(pwd)/tests/fixtures/images/house.png
draw() {  # name, scenario lines after the base's (its bounds left out), extra options
  local scenario=$out/$1.yaml
  sed '/^bounds:/,$d' "$base" | sed "s/^name: .*/name: $1/; s/type: impedance/type: $controller/" > "$scenario"
  printf "%b" "$2" >> "$scenario"
  build/bin/baxter-draw run "$scenario" --out "$out/$1" --quiet $3 > /dev/null 2>&1 || true
}
controller=position  # it cannot find the paper by itself: the estimate's rows
draw none_position "" ""
ref=$out/none_position/metrics.json  # where the unperturbed drawing lies
row() {  # name, label, correction, lines without, lines with, options without, options with
  draw "$1" "$4" "$6"
  local without_controller=$controller
  controller=${with_controller:-$controller}  # a row whose correction is another controller
  draw "$1_corrected" "$5" "$7"
  controller=$without_controller
  python3 - "$ref" "$out/$1/metrics.json" "$out/$1_corrected/metrics.json" "$2" "$3" <<'PY'
import json, math, sys
def load(path):
    try:
        return json.load(open(path))
    except (OSError, ValueError):
        return {}
ref, without, with_ = (load(p) for p in sys.argv[1:4])
def shift(m):
    s, r = m.get("truth_drawing_shift_mm"), ref.get("truth_drawing_shift_mm")
    return "%.2f" % math.hypot(s[0] - r[0], s[1] - r[1]) if s and r and None not in s else "-"
def f(m, key, digits):
    v = m.get(key)
    return ("%.*f" % (digits, v)) if isinstance(v, (int, float)) and not isinstance(v, bool) else "-"
def outcome(m):
    if not m:
        return "no result"
    # (The runs have no bounds: a drawing that ends is done, however bad.)
    return "done" if m.get("completed") and not m.get("failure") else m.get("failure") or "stopped"
def pair(a, b):
    return a + " → " + b
print("| %s | %s | %s | %s | %s | %s | %s |" % (
    sys.argv[4], sys.argv[5], pair(outcome(without), outcome(with_)), pair(shift(without), shift(with_)),
    pair(f(without, "truth_coverage", 3), f(with_, "truth_coverage", 3)),
    pair(f(without, "truth_chamfer_mm", 2), f(with_, "truth_chamfer_mm", 2)),
    pair(f(without, "coverage", 3), f(with_, "coverage", 3))))
PY
}
visual="session:\n  sheet_estimate: {method: visual}\n"
touch="session:\n  sheet_estimate: {method: visual_then_touch}\n"
row believed_high "sheet believed 30 mm high (position control)" "the touch (visual_then_touch)" \
  "session:\n  sheet_estimate: {method: visual, believed_offset_mm: [0, 0, -30]}\n" \
  "session:\n  sheet_estimate: {method: visual_then_touch, believed_offset_mm: [0, 0, -30]}\n" "" ""
row believed_tilt "sheet believed tilted 2° (position control)" "the touch (visual_then_touch)" \
  "session:\n  sheet_estimate: {method: visual, believed_rotation_deg: [2, 0, 0]}\n" \
  "session:\n  sheet_estimate: {method: visual_then_touch, believed_rotation_deg: [2, 0, 0]}\n" "" ""
long="perturbations:\n  pen_tip_offset_mm: [0, 0, 5]\n"
row pen_long "pen 5 mm longer than its model (position control)" "the touch (visual_then_touch)" \
  "$visual$long" "$touch$long" "" ""
slip="perturbations:\n  pen_slip_time_s: 45\n  pen_slip_mm: -3\n"
with_controller=impedance
row pen_slip "pen slips 3 mm into the gripper mid-drawing (position control)" \
  "a force-controlled pen (impedance)" "$slip" "$slip" "" ""
with_controller=
controller=impedance  # the default's
draw none "" ""
ref=$out/none/metrics.json
mount="perturbations:\n  camera_offset_mm: [6, -5, 6]\n  camera_rotation_deg: [1.2, -1, 1.2]\n"
row mount "camera mount 9.8 mm, 2.0°" "calibration (run --calibrate)" "$mount" "$mount" "" "--calibrate"
tip="perturbations:\n  pen_tip_offset_mm: [3, -4, 0]\n"
row pen_tip "pen tip 5 mm off across the pen" "calibration (run --calibrate)" "$tip" "$tip" "" "--calibrate"
joints="perturbations:\n  joint_offset_mrad: 3\n"
row joints "joint encoders within 3 mrad" "calibration (run --calibrate)" "$joints" "$joints" "" "--calibrate"
wide="  lens_distortion: [-0.3, 0.1, 0, 0, -0.015]\n"
row lens_wide "a wide-angle lens (k1 -0.3)" "the lens reported (camera_info's D)" \
  "perturbations:\n$wide  lens_distortion_reported: false\n" "perturbations:\n$wide" "" ""
factory="  lens_distortion: [0.02909, -0.08375, -0.00109, 0.00255, 0.03253]\n"
row lens_factory "Baxter's factory lens" "the lens reported (camera_info's D)" \
  "perturbations:\n$factory  lens_distortion_reported: false\n" "perturbations:\n$factory" "" ""
far="perturbations:\n  camera_offset_mm: [0, 0, -30]\n"
row camera_far "camera 30 mm off along its axis" "the dot search (sheet_search)" \
  "session:\n  sheet_search: {places: 0}\n$far" "$far" "" ""
moved="perturbations:\n  sheet_move_time_s: 25\n  sheet_move_mm: [30, -20]\n  sheet_move_deg: 8\n"
row sheet_moved "sheet moved 36 mm and 8° mid-drawing" "tracking (sheet_tracking.between_strokes)" \
  "$moved" "session:\n  sheet_tracking: {between_strokes: true}\n$moved" "" ""
# The fast house, from the completion's test scenario (its own base).
sed '/^session:/,$d' tests/fixtures/scenarios/house_fast_position.yaml |
  sed "s|path: ../images/house.png|path: $house|" > "$out/house_base.yaml"
base=$(cd "$out" && pwd)/house_base.yaml
ref=/dev/null  # the house's place is not the smiley's
row house_fast "the house at 0.1 m/s, position control" "completion (2 passes)" \
  "" "session:\n  completion: {passes: 2}\n" "" ""
