#include "report/drawing_report.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "io/child_process.h"
#include "io/interrupt.h"
#include "io/text_file.h"
#include "report/plot_script.h"
#include "report/run_log.h"

namespace baxter {

namespace fs = std::filesystem;

namespace {

void writePicture(const fs::path& path, const cv::Mat& image) {
  if (image.empty()) return;
  if (!cv::imwrite(path.string(), image))
    throw std::runtime_error(path.string() + ": cannot write the picture");
}

// A drawing picture as people look at it: dark strokes on white.
cv::Mat onPaper(const cv::Mat& ink) {
  cv::Mat picture;
  cv::bitwise_not(ink, picture);
  return picture;
}

}  // namespace

void writeRunOutputs(const std::string& folder, const SessionResult& result, nlohmann::json metrics,
                     const RunContext& context) {
  const fs::path partial(folder);
  writePicture(partial / "expected.png", onPaper(result.expected.ink));
  writePicture(partial / "planned.png", onPaper(result.planned.ink));
  writePicture(partial / "drawn.png", onPaper(result.drawn.ink));
  writePicture(partial / "drawn_front_view.png", result.drawn_front_view);
  if (!result.truth.ink.empty()) {
    writePicture(partial / "truth.png", onPaper(result.truth.ink));
    writePicture(partial / "truth_breaks.png", breaksPicture(result.truth_expected, result.truth,
                                                             result.truth_breaks.missing, result.truth_view));
  }
  if (!result.drawn.ink.empty())
    writePicture(partial / "breaks.png",
                 breaksPicture(result.expected, result.drawn, result.drawn_breaks.missing, result.view));
  writePicture(partial / "camera_before.png", result.camera_before.image);
  writePicture(partial / "camera_after.png", result.camera_after.image);
  if (!context.strokes_svg.empty())
    writeTextFileAtomically((partial / "strokes.svg").string(), context.strokes_svg);
  writeTextFileAtomically((partial / "scenario.yaml").string(), context.effective_scenario);
  writeLogCsv((partial / "log.csv").string(), result.log, result.sheet.rMo);
  // The plots need no more points than they have pixels across.
  writeLogCsv((partial / "plot_data.csv").string(), result.log, result.sheet.rMo,
              std::max<size_t>(1, result.log.size() / 1500));
  ForceBand band;
  band.min = metrics["pen_force_band_n"][0].get<double>();
  band.max = metrics["pen_force_band_n"][1].get<double>();
  writeTextFileAtomically((partial / "plots.gp").string(), plotScript(band));
  std::string plots_missing;
  if (interruptRequested()) {
    plots_missing = "the run was interrupted";
  } else {
    // An argument vector, never a shell: the folder's name is only data.
    ChildSpec gnuplot;
    gnuplot.argv = {"gnuplot", "plots.gp"};
    gnuplot.working_dir = partial.string();
    gnuplot.stdout_path = (partial / "gnuplot.log").string();
    gnuplot.stderr_path = "=stdout";
    const ChildExit plotted = runChild(gnuplot);
    if (!plotted.started)
      plots_missing = "gnuplot was not found (Debian package gnuplot-nox)";
    else if (!plotted.succeeded())
      plots_missing = "gnuplot failed (" + plotted.describe() + ", see gnuplot.log)";
  }
  if (interruptRequested()) {  // while plotting, say
    metrics["interrupted"] = true;
    metrics["interrupt_signal"] = interruptSignal();
  }
  writeTextFileAtomically((partial / "metrics.json").string(), metrics.dump(2) + "\n");
  writeTextFileAtomically((partial / "report.html").string(), reportHtml(metrics, context, plots_missing));
  std::error_code error;
  for (const auto& [name, source] : context.extra_files) {
    fs::rename(source, partial / name, error);
    if (error) {  // another file system: copy, then remove
      error.clear();
      fs::copy_file(source, partial / name, fs::copy_options::overwrite_existing, error);
      if (error)
        throw std::runtime_error(source + ": cannot move it into " + folder + " (" + error.message() + ")");
      fs::remove(source, error);
    }
  }
}

}  // namespace baxter
