#include "io/result_folder.h"

#include <signal.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace baxter {

namespace fs = std::filesystem;

const char* const kResultMarker = ".baxter-draw-result";

namespace {

const char* stateName(ResultState state) {
  switch (state) {
    case ResultState::kComplete:
      return "complete";
    case ResultState::kStopped:
      return "stopped";
    case ResultState::kInterrupted:
      return "interrupted";
    case ResultState::kFailed:
      return "failed";
  }
  return "complete";
}

void writeMarker(const fs::path& folder, const std::string& state) {
  std::ofstream out(folder / kResultMarker, std::ios::trunc);
  out << "baxter-draw result: " << state << "\n";
  if (!out) throw std::runtime_error(folder.string() + ": cannot write its marker file");
}

// A folder that holds nothing is no one's data.
bool isEmptyFolder(const fs::path& folder) {
  std::error_code error;
  return fs::is_directory(folder, error) && fs::is_empty(folder, error) && !error;
}

// The one line that refuses a path that is not ours to replace.
void checkReplaceable(const fs::path& path, const std::string& shown) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path, error);
  if (!fs::exists(status)) return;
  if (fs::is_symlink(status))
    throw std::runtime_error(shown + ": is a symbolic link; give the folder itself (nothing was written)");
  if (!fs::is_directory(status))
    throw std::runtime_error(shown +
                             ": exists and is not a folder; nothing was written (choose another --out)");
  if (isResultFolder(path.string()) || isEmptyFolder(path)) return;
  throw std::runtime_error(shown + ": exists and is not a result of this program (it has no " +
                           kResultMarker +
                           " file); nothing was written: choose another --out, or remove it yourself");
}

// Partial folders beside target left by processes that no longer run.
void removeStalePartials(const fs::path& parent, const std::string& name) {
  std::error_code error;
  const std::string prefix = name + ".partial-";
  for (fs::directory_iterator it(parent, error), end; !error && it != end; it.increment(error)) {
    const std::string entry = it->path().filename().string();
    if (entry.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = entry.substr(prefix.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(digits.c_str(), nullptr, 10);
    const bool alive = pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    if (alive || !isResultFolder(it->path().string())) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

fs::path normalised(const std::string& target) {
  if (target.empty()) throw std::runtime_error("--out: the output folder is missing");
  fs::path path = fs::path(target).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();  // "out/" is "out"
  const std::string last = path.filename().string();
  if (last.empty() || last == "." || last == ".." || path == path.root_path()) {
    throw std::runtime_error(target +
                             ": give the output a folder name of its own (such as out/smiley), not '.', "
                             "'..' or '/'");
  }
  return path;
}

fs::path parentOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

}  // namespace

bool isResultFolder(const std::string& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) return false;
  if (fs::is_regular_file(fs::path(folder) / kResultMarker, error)) return true;
  // A drawing's result from before the marker: its three own files, and
  // nothing this project does not write.
  static const char* const kOwn[] = {"metrics.json", "scenario.yaml", "report.html"};
  for (const char* file : kOwn) {
    if (!fs::is_regular_file(fs::path(folder) / file, error)) return false;
  }
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const std::string ext = it->path().extension().string();
    const bool ours = ext == ".png" || ext == ".csv" || ext == ".json" || ext == ".yaml" || ext == ".html" ||
                      ext == ".svg" || ext == ".gp" || ext == ".log" || ext == ".bag";
    if (!ours || it->is_directory()) return false;
  }
  return !error;
}

std::string safePathComponent(const std::string& name) {
  std::string safe;
  for (char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.';
    safe += plain ? c : '_';
    if (safe.size() == 100) break;
  }
  for (char& c : safe) {
    if (c != '.') break;
    c = '_';
  }
  return safe.empty() ? std::string("unnamed") : safe;
}

std::string checkResultTarget(const std::string& target) {
  const fs::path path = normalised(target);
  const std::string shown = path.string();
  checkReplaceable(path, shown);
  checkReplaceable(parentOf(path) / (path.filename().string() + ".previous"), shown + ".previous");
  const fs::path parent = parentOf(path);
  std::error_code error;
  fs::create_directories(parent, error);
  if (error || !fs::is_directory(parent)) {
    throw std::runtime_error(shown + ": the output folder cannot be written (" +
                             (error ? error.message() : std::string("its parent is not a folder")) + ")");
  }
  if (access(parent.c_str(), W_OK | X_OK) != 0) {
    throw std::runtime_error(shown + ": the output folder cannot be written (" + std::strerror(errno) + ")");
  }
  return shown;
}

ResultFolder::ResultFolder(const std::string& target) : target_(checkResultTarget(target)) {
  const fs::path path(target_);
  const fs::path parent = parentOf(path);
  removeStalePartials(parent, path.filename().string());
  const fs::path partial = parent / (path.filename().string() + ".partial-" + std::to_string(getpid()));
  std::error_code error;
  fs::remove_all(partial, error);
  if (!fs::create_directory(partial, error) || error) {
    throw std::runtime_error(target_ + ": the output folder cannot be written (" + error.message() + ")");
  }
  writeMarker(partial, "in progress");
  partial_ = partial.string();
}

ResultFolder::~ResultFolder() {
  if (finished_ || partial_.empty()) return;
  std::error_code error;
  fs::remove_all(partial_, error);
}

void ResultFolder::mark(ResultState state) {
  writeMarker(partial_, stateName(state));
  marked_ = true;
  marked_state_ = state;
}

void ResultFolder::finish(ResultState state) {
  const fs::path target(target_);
  // Checked again: another program may have put something there meanwhile.
  checkReplaceable(target, target_);
  const fs::path previous = parentOf(target) / (target.filename().string() + ".previous");
  checkReplaceable(previous, previous.string());
  if (!marked_ || marked_state_ != state) mark(state);
  std::error_code error;
  if (fs::exists(fs::symlink_status(target, error))) {
    fs::remove_all(previous, error);
    error.clear();
    fs::rename(target, previous, error);
    if (error)
      throw std::runtime_error(target_ + ": cannot move the earlier results aside (" + error.message() + ")");
  }
  fs::rename(partial_, target, error);
  if (error)
    throw std::runtime_error(target_ + ": cannot put the results in place (" + error.message() + ")");
  finished_ = true;
}

}  // namespace baxter
