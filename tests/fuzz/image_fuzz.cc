// libFuzzer target: the image path of the stroke planner on arbitrary
// bytes (decoded by OpenCV, bounded in size, thinned and traced). Images
// are held to a megapixel so that each input takes milliseconds.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <vector>

#include "planning/stroke_extraction.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  baxter::StrokeExtractionConfig config;
  config.max_image_side = 2000;
  config.max_input_pixels = 1000L * 1000L;
  config.max_image_pixels = 512L * 512L;
  try {
    const baxter::RasterStrokes raster =
        baxter::extractStrokesFromBytes(std::vector<unsigned char>(data, data + size), config, "fuzz.png");
    baxter::pixelStrokesToSheet(raster, 1e-3);
  } catch (const std::exception&) {
  }
  return 0;
}
