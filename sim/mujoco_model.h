// Owning handles for a MuJoCo model and its data, loaded from MJCF text held
// in memory, with every compiler and runtime warning collected.
#pragma once

#include <mujoco/mujoco.h>
#include <memory>
#include <string>
#include <vector>

namespace baxter {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text; throws std::runtime_error with MuJoCo's message and
// source_name. Warnings MuJoCo printed while compiling are appended to
// warnings when it is given.
MjModelPtr loadMjcf(const std::string& xml, const std::string& source_name,
                    std::vector<std::string>* warnings = nullptr);

// Warnings MuJoCo raised through mju_warning since the last call (thread
// safe; collected instead of printed once this is first called).
std::vector<std::string> takeMujocoWarnings();

// The id of a named element, or a thrown error naming what was missing.
int mujocoId(const mjModel* m, mjtObj type, const std::string& name);

// MuJoCo's version as text, e.g. "2.2.2".
std::string mujocoVersion();

}  // namespace baxter
