// Where the hand camera looks for the sheet when the initial pose does not
// show its four dots: the left arm backs the camera away along its optical
// axis (more of the table in view, the dots smaller) and tilts it in a small
// cross (the view swept across the table: a tilt of t moves the picture by
// about fx tan t, 110 px at 15 degrees in the 640x400 window, where a 40 mm
// move across moves it by 27 px), looking again from each place, until the
// four dots are found or every place has been tried. A camera mounted off
// its believed pose, a part of the hand covering some of the view or a
// sheet near the edge of the view then still finds the sheet.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace baxter {

struct SheetSearchConfig {
  // Places to look from besides the initial pose, in the order of
  // sheetSearchOffsets; 0: the initial pose only (the thesis).
  int places = 19;
  double back_away = 0.06;  // m, the step of backing away (at most three steps)
  double tilt = 0.26;       // rad, the cross's tilt about the camera's x and y axes
  int pictures_per_place = 10;

  template <class Archive>
  void serialize(Archive& a) {
    a.integer("places", places, 0, 19);
    a.scaled("back_away_mm", back_away, 1000.0, 0, 200);
    a.scaled("tilt_deg", tilt, M_PI / 180.0, 0, 45);
    a.integer("pictures_per_place", pictures_per_place, 1, 100);
  }
};

// The camera's moves from its initial pose, in its own frame (x, y across
// the picture, z along the optical axis, so backing away is negative z;
// the tilt about the camera's own centre), in the order they are tried:
// backed away one, two and three steps, then tilted about +x, -x, +y and -y
// at the initial distance and at one, two and three steps back.
// config.places of them at most; none the same as another or as the
// initial pose.
std::vector<Eigen::Isometry3d> sheetSearchMoves(const SheetSearchConfig& config);

}  // namespace baxter
