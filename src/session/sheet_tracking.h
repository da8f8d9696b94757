// Following a sheet that is moved while the robot draws (the scenario's
// session.sheet_tracking): before each stroke, while the pen rests above the
// paper, the hand camera's picture is searched for the four dots, and a
// sheet moved in its plane since the first such picture has the drawing
// go on in its new place.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>

namespace baxter {

struct SheetTrackingConfig {
  // Off by default: the thesis's drawing trusts the estimate it began with.
  bool between_strokes = false;
  // A move smaller than both of these is the camera's noise.
  double min_shift = 0.001;       // m
  double min_rotation_deg = 0.3;  // deg

  template <class Archive>
  void serialize(Archive& a) {
    a.boolean("between_strokes", between_strokes);
    a.scaled("min_shift_mm", min_shift, 1000.0, 0, 100);
    a.number("min_rotation_deg", min_rotation_deg, 0, 30);
  }
};

// A move of the sheet the camera saw, and the estimate the drawing went on
// with from then.
struct SheetMoveSeen {
  double time = 0.0;      // robot time of the picture
  size_t first_tick = 0;  // the log's first tick drawn on the moved sheet
  // The move in the sheet's own frame as first seen: along its x and y (m)
  // and about its normal (rad).
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double rotation = 0.0;
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();  // the estimate until then
  Eigen::Isometry3d rMo = Eigen::Isometry3d::Identity();     // and from then on
};

}  // namespace baxter
