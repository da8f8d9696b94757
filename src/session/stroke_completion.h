// Completing a drawing (the scenario's session.completion): after the
// drawing the hand camera's final picture is compared with the plan, every
// stretch of a stroke with no ink near it (missingStretches) is drawn again
// as a short stroke, and the drawing is looked at again, for at most
// `passes` passes. Only the camera judges what is missing, so it runs the
// same on the robot; ink drawn where none was wanted cannot be taken off,
// and the metrics report what the passes added.
#pragma once

#include <string>
#include <vector>

#include "evaluation/missing_stretches.h"

namespace baxter {

struct CompletionConfig {
  // How many times the drawing is looked at and its missing stretches
  // drawn; 0 never (the thesis's drawing, and every scenario's default).
  int passes = 0;
  // m/s, the pen's largest speed on the paper along a stretch drawn again;
  // 0 the drawing's own (planning.max_speed).
  double max_speed = 0.03;
  MissingStretchConfig stretches;
  // m: the stretches are drawn on the paper where the pen found it while
  // drawing (the median height of the pen tip in contact, less the touch's
  // indentation) when that is at least this far from the sheet's estimate.
  double min_paper_offset = 0.001;

  template <class Archive>
  void serialize(Archive& a) {
    a.integer("passes", passes, 0, 10);
    a.number("max_speed", max_speed, 0, 1);
    a.number("tolerance_mm", stretches.tolerance_mm, 0.1, 20);
    a.number("min_length_mm", stretches.min_length_mm, 0.1, 1000);
    a.number("join_gap_mm", stretches.join_gap_mm, 0, 1000);
    a.number("overlap_mm", stretches.overlap_mm, 0, 100);
    a.number("step_mm", stretches.step_mm, 0.05, 5);
    a.scaled("min_paper_offset_mm", min_paper_offset, 1000.0, 0, 100);
  }
};

// One look at the drawing and what it drew again.
struct CompletionPass {
  // What the camera saw before the pass (its coverage and the stretches it
  // found missing), and the twin's truth beside it (NaN on the robot).
  double coverage_before = 0.0;
  double truth_coverage_before = 0.0;
  double truth_spurious_ink_before = 0.0;
  // The drawn line farther than the tolerance from the plan (mm, the
  // camera's and the truth's; compareDrawings' extra_length_mm): what a pass
  // adds to it is ink that cannot be taken off.
  double extra_length_before_mm = 0.0;
  double truth_extra_length_before_mm = 0.0;
  std::vector<MissingStretch> stretches;
  double drawn_length_mm = 0.0;  // the pen-down length of the stretches drawn
  double time_s = 0.0;           // robot time of the pass, from its first move to its final picture
  bool drawn = false;            // false: looked only (nothing missing, or the pass could not draw)
  std::string note;              // why it did not draw, when it did not
};

}  // namespace baxter
