// Where the model files (URDF, named poses) are found.
#pragma once

#include <string>

namespace baxter {

// The models/ folder: $BAXTER_MODELS_DIR if set, else the source tree's
// models/ folder recorded at build time.
std::string modelsDirectory();

// models/baxter.urdf.
std::string defaultUrdfPath();

// models/poses.yaml.
std::string defaultPosesPath();

}  // namespace baxter
