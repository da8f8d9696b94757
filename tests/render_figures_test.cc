// The hand camera's rendering costs, printed and recorded as test
// properties (ctest -R render_figures -V shows them). Timings depend on the
// machine and its load: nothing here is asserted.
#include <gtest/gtest.h>

#include <iostream>

#include "mujoco_twin.h"
#include "render_bench.h"

namespace baxter {
namespace {

TEST(RenderFigures, PrintsTheRenderingCosts) {
  const RenderFigures figures = measureRenderFigures(50);
  std::cout << "first_frame_ms " << figures.first_frame_ms << "\nframe_after_ink_ms "
            << figures.frame_after_ink_ms << "\nframe_ms " << figures.frame_ms << "\n";
  ::testing::Test::RecordProperty("first_frame_ms", std::to_string(figures.first_frame_ms));
  ::testing::Test::RecordProperty("frame_after_ink_ms", std::to_string(figures.frame_after_ink_ms));
  ::testing::Test::RecordProperty("frame_ms", std::to_string(figures.frame_ms));
}

}  // namespace
}  // namespace baxter
