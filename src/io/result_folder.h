// The result-folder rule every program keeps: a program replaces only a
// folder that a program of this project made (it holds the marker file
// .baxter-draw-result), refuses any other existing path before any work
// starts, writes into a partial folder beside the target and moves it into
// place only when it is whole, keeping the earlier result as NAME.previous.
#pragma once

#include <string>

namespace baxter {

// The marker file's name inside every result folder.
extern const char* const kResultMarker;

// How a result ended, as its marker file says: complete (done, whatever its
// judgement), stopped (a safe stop or a robot fault ended it early), failed
// (it could not start or could not be judged: the dots not found, the
// drawing out of reach), interrupted (Ctrl-C, SIGTERM).
enum class ResultState { kComplete, kStopped, kInterrupted, kFailed };

// A result folder being written. Construction checks the target and makes
// the partial folder; finish() puts it in place; destruction without
// finish() removes the partial folder (an error left nothing behind).
class ResultFolder {
 public:
  // Checks target (one clear line naming it when it is a file, a folder
  // this project did not make, ".", unwritable), removes partial folders
  // of dead processes beside it, and makes a fresh partial folder. what
  // names the result in messages ("the drawing's results").
  explicit ResultFolder(const std::string& target);
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  // Where to write now (the partial folder).
  const std::string& path() const { return partial_; }
  // Where the result will be (the normalised target).
  const std::string& target() const { return target_; }

  // Writes the marker's final state into the partial folder now, so that
  // the files written after it are the folder's last. Throws naming the
  // folder.
  void mark(ResultState state);

  // Marks the partial folder with state (unless mark() already did) and
  // puts it in place of the target; an earlier result moves to
  // target.previous. Throws naming the target.
  void finish(ResultState state = ResultState::kComplete);

 private:
  std::string target_;
  std::string partial_;
  bool finished_ = false;
  bool marked_ = false;
  ResultState marked_state_ = ResultState::kComplete;
};

// Checks, before any work, that target could become a result folder (the
// checks of ResultFolder's constructor, nothing made); returns the
// normalised path. Throws one line naming target.
std::string checkResultTarget(const std::string& target);

// Whether folder is a result folder of this project: it has the marker, or
// it is a drawing's result from before the marker (metrics.json,
// scenario.yaml and report.html, and only files of the kinds a run writes).
bool isResultFolder(const std::string& folder);

// A name from a scenario made safe as one path component: letters, digits,
// '.', '-', '_' kept, anything else '_', no leading dot, at most 100
// characters, never empty.
std::string safePathComponent(const std::string& name);

}  // namespace baxter
