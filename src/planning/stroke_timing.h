// Timing: strokes become a PenTrajectory, one sample per control tick, with
// the pen-up moves between strokes (up to the hover height above each
// stroke's last point, across, and down onto the next one's first point).
#pragma once

#include <vector>

#include "planning/pen_trajectory.h"
#include "planning/stroke.h"

namespace baxter {

// How the pen's speed along the path is chosen.
enum class TimingMethod {
  // Bounded acceleration along the path; each corner rounded within a small
  // deviation and taken at the speed the acceleration allows across it, so
  // that the sharper the corner the slower the pen, down to a stop for a
  // reversal. The reference never asks for more than the arm can follow.
  kSpeedProfile,
  // The thesis (METHOD.md §4.1 step 5): one point per tick at the maximum
  // speed, points inserted where a step would be too long; the speed jumps
  // at every start, stop and corner.
  kThesisConstantSpeed,
};

// Parameters of the timing, SI units.
struct StrokeTimingConfig {
  TimingMethod method = TimingMethod::kSpeedProfile;
  double period = 0.002;                  // s, the control period
  double max_drawing_speed = 0.05;        // m/s, pen on the paper
  double max_acceleration = 0.5;          // m/s^2, along the path and, in corners, across it
  double corner_deviation = 2.5e-4;       // m, how far a rounded corner may pass inside the drawn one
  double pen_up_speed = 0.10;             // m/s, above the paper
  double hover_height = 0.05;             // m, above the paper between strokes
  double landing_height = 0.01;           // m, the last part of each descent, taken at the landing speed
  double landing_speed = 0.02;            // m/s, onto the paper
  double travel_corner_deviation = 0.01;  // m, rounding of the corners of the pen-up path
  double max_step = 0.001;                // m, the largest distance between consecutive samples
};

// Throws std::runtime_error naming the first field out of range and its value.
void validateTimingConfig(const StrokeTimingConfig& config);

// The timed motion, in the sheet frame (z = 0 on the paper, z < 0 above).
// It starts at rest at the hover height above the first stroke's first
// point and ends at rest at the hover height above the last stroke's last
// point. Samples on the paper of stroke i have drawing true and stroke i,
// the others drawing false and stroke -1.
PenTrajectory timeStrokes(const std::vector<Stroke>& strokes, const StrokeTimingConfig& config = {});

// Figures of a trajectory.
struct TrajectoryFigures {
  int strokes = 0;               // runs of drawing samples
  double pen_down_length = 0.0;  // m, path length between consecutive drawing samples
  double pen_up_length = 0.0;    // m, the rest of the path (above the paper)
  double duration = 0.0;         // s, the estimated drawing time
};

// The figures, measured on the samples.
TrajectoryFigures measureTrajectory(const PenTrajectory& trajectory);

}  // namespace baxter
