#include "model/model_files.h"

#include <cstdlib>

#ifndef BAXTER_MODELS_DIR
#error "BAXTER_MODELS_DIR must be defined by the build"
#endif

namespace baxter {

std::string modelsDirectory() {
  const char* overridden = std::getenv("BAXTER_MODELS_DIR");
  if (overridden != nullptr && overridden[0] != '\0') return overridden;
  return BAXTER_MODELS_DIR;
}

std::string defaultUrdfPath() { return modelsDirectory() + "/baxter.urdf"; }

std::string defaultPosesPath() { return modelsDirectory() + "/poses.yaml"; }

}  // namespace baxter
