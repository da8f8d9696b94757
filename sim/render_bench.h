// The hand camera's rendering costs as the twin pays them, for benchmarks.
#pragma once

namespace baxter {

// Wall times, ms, of the simulation thread's picture requests
// (MujocoTwin::cameraImage of the left hand camera, prepared and drawn).
struct RenderFigures {
  // The first picture of a twin, asked about 100 ms after the twin was
  // built while the simulation stepped on: what is left of creating the
  // renderer, and the picture. The median of three twins.
  double first_frame_ms = 0;
  // A picture after a few millimetres of ink (one short line, its
  // rectangle sent to the renderer), the mean of frames pictures.
  double frame_after_ink_ms = 0;
  // A picture of an unchanged scene, the mean of frames pictures.
  double frame_ms = 0;
};

// Builds twins of the default configuration and measures; frames >= 1.
RenderFigures measureRenderFigures(int frames);

}  // namespace baxter
