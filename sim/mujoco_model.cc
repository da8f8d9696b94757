#include "mujoco_model.h"

#include <cstring>
#include <mutex>
#include <stdexcept>

namespace baxter {

namespace {

std::mutex warnings_mutex;
std::vector<std::string> pending_warnings;

void collectWarning(const char* message) {
  std::lock_guard<std::mutex> lock(warnings_mutex);
  pending_warnings.emplace_back(message);
}

void installWarningHandler() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = collectWarning; });
}

}  // namespace

std::vector<std::string> takeMujocoWarnings() {
  installWarningHandler();
  std::lock_guard<std::mutex> lock(warnings_mutex);
  std::vector<std::string> out;
  out.swap(pending_warnings);
  return out;
}

MjModelPtr loadMjcf(const std::string& xml, const std::string& source_name,
                    std::vector<std::string>* warnings) {
  installWarningHandler();
  takeMujocoWarnings();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file_name = "baxter_draw_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file_name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error(source_name + ": cannot place the model in MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), file_name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* model = mj_loadXML(file_name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw std::runtime_error(source_name + ": MuJoCo cannot compile the model: " + error);
  std::vector<std::string> found = takeMujocoWarnings();
  if (error[0] != '\0') found.insert(found.begin(), error);
  if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
  return MjModelPtr(model);
}

int mujocoId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw std::runtime_error("MuJoCo model has no " + std::string(mju_type2Str(type)) + " named '" + name +
                             "'");
  }
  return id;
}

std::string mujocoVersion() { return mj_versionString(); }

}  // namespace baxter
