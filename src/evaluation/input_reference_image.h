// The expected picture of a drawing from the input itself (an image's ink,
// an SVG's paths, a shape's true curves) rather than from the planned
// strokes, so that what planning loses or adds shows in compareDrawings.
#pragma once

#include "evaluation/drawing_evaluation.h"
#include "planning/input_reference.h"

namespace baxter {

// The reference in the front view. An image's ink is warped there (its map
// to the sheet, then the view's) and keeps its own line width; its centre
// line is centreLineOf the warped ink, as a drawn picture's is. Paths are
// drawn as pathImage draws them, stroke_width_m wide. An empty reference
// gives an empty picture.
DrawingImage referenceImage(const InputReference& reference, const FrontView& view,
                            double stroke_width_m = 0.002);

}  // namespace baxter
