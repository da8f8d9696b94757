// libFuzzer target: the SVG reader on arbitrary bytes, then the stroke
// order of what it read. A refusal (std::exception) is an answer; only a
// crash, a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "planning/stroke_order.h"
#include "planning/svg_strokes.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const baxter::SvgStrokes svg =
        baxter::parseSvgStrokes(std::string(reinterpret_cast<const char*>(data), size), 1e-4, "fuzz.svg");
    if (svg.strokes.size() <= 5000) baxter::orderStrokes(svg.strokes);
  } catch (const std::exception&) {
  }
  return 0;
}
