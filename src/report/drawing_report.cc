#include "report/drawing_report.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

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

// The completion at a glance: the expected drawing in grey, the camera's
// drawing before the first pass in black, each pass's stretches drawn again
// over it (the first green, the second orange, later ones violet) and the
// stretches still missing after the last in red.
cv::Mat completionPicture(const SessionResult& result) {
  const FrontView& view = result.view;
  cv::Mat picture(view.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  if (!result.expected.ink.empty()) picture.setTo(cv::Scalar(215, 215, 215), result.expected.ink);
  if (!result.first_pass_drawn.ink.empty())
    picture.setTo(cv::Scalar(40, 40, 40), result.first_pass_drawn.ink);
  const int width = std::max(1, static_cast<int>(std::lround(0.8 * view.px_per_mm)));
  auto stroke = [&](const std::vector<MissingStretch>& stretches, const cv::Scalar& colour) {
    for (const MissingStretch& stretch : stretches) {
      std::vector<cv::Point> line;
      for (const Eigen::Vector2d& p : stretch.path) {
        const cv::Point2d q = view.pixel(p);
        line.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
      }
      cv::polylines(picture, line, false, colour, width, cv::LINE_AA);
    }
  };
  const cv::Scalar colours[] = {cv::Scalar(0, 170, 0), cv::Scalar(0, 140, 255), cv::Scalar(200, 60, 160)};
  for (size_t k = 0; k < result.completion.size(); ++k) {
    if (result.completion[k].drawn) stroke(result.completion[k].stretches, colours[std::min<size_t>(k, 2)]);
  }
  stroke(result.completion_remaining, cv::Scalar(0, 0, 230));
  return picture;
}

}  // namespace

cv::Mat dotSearchPicture(const SheetEstimate& sheet, bool found) {
  const cv::Mat& image = sheet.last_frame.image;
  if (image.empty()) return {};
  cv::Mat colour;
  if (image.channels() == 1)
    cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
  else
    colour = image.clone();
  // A picture too dark to see in (an exposure the dots were lost in) is
  // stretched to the full grey range, and says so.
  const bool brightened = cv::mean(colour)[0] + cv::mean(colour)[1] + cv::mean(colour)[2] < 3 * 40.0;
  if (brightened) cv::normalize(colour, colour, 0, 255, cv::NORM_MINMAX);
  // The caption goes on a band above the picture, covering none of it.
  constexpr int kBand = 24;
  cv::Mat picture;
  cv::copyMakeBorder(colour, picture, kBand, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
  const cv::Scalar green(0, 200, 0), red(0, 0, 255);
  auto at = [](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())) + kBand);
  };
  std::string caption;
  if (found) {
    for (size_t i = 0; i < sheet.dot_pixels.size(); ++i) {
      cv::circle(picture, at(sheet.dot_pixels[i]), 12, green, 2, cv::LINE_AA);
      cv::putText(picture, std::to_string(i + 1), at(sheet.dot_pixels[i]) + cv::Point(14, -8),
                  cv::FONT_HERSHEY_SIMPLEX, 0.6, green, 2, cv::LINE_AA);
    }
    caption = "the 4 dots found, in their order";
  } else {
    for (const Eigen::Vector2d& candidate : sheet.dot_candidates)
      cv::circle(picture, at(candidate), 12, red, 2, cv::LINE_AA);
    caption = "not found: " + std::to_string(sheet.dot_candidates.size()) + " dot-like blob" +
              (sheet.dot_candidates.size() == 1 ? "" : "s") + " in picture " + std::to_string(sheet.frames) +
              " of " + std::to_string(sheet.frames);
  }
  if (brightened) caption += " (brightened)";
  cv::putText(picture, caption, cv::Point(6, kBand - 7), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              found ? green : cv::Scalar(80, 80, 255), 1, cv::LINE_AA);
  return picture;
}

cv::Mat sheetSearchPicture(const std::vector<SheetSearchPlace>& places) {
  if (places.empty()) return {};
  // Each place's last picture with what its search found, at half its
  // size, four to a row, named by the camera's move.
  constexpr int kColumns = 4;
  constexpr int kLabel = 20;
  std::vector<cv::Mat> tiles;
  cv::Size tile_size;
  for (const SheetSearchPlace& place : places) {
    cv::Mat tile = dotSearchPicture(place.seen, place.found);
    if (!tile.empty()) {
      cv::resize(tile, tile, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
      tile_size = tile.size();
    }
    tiles.push_back(tile);
  }
  if (tile_size.area() == 0) tile_size = cv::Size(320, 212);
  const int rows = static_cast<int>((places.size() + kColumns - 1) / kColumns);
  cv::Mat sheet(rows * (tile_size.height + kLabel), kColumns * tile_size.width, CV_8UC3,
                cv::Scalar(40, 40, 40));
  for (size_t i = 0; i < places.size(); ++i) {
    const SheetSearchPlace& place = places[i];
    const cv::Point corner(static_cast<int>(i % kColumns) * tile_size.width,
                           static_cast<int>(i / kColumns) * (tile_size.height + kLabel));
    char label[160];
    const Eigen::AngleAxisd tilt(place.move.linear());
    const Eigen::Vector3d axis = tilt.angle() * tilt.axis() * 180.0 / M_PI;
    if (place.move.isApprox(Eigen::Isometry3d::Identity()))
      std::snprintf(label, sizeof(label), "%zu: initial pose", i);
    else if (std::abs(axis.z()) < 0.5)
      std::snprintf(label, sizeof(label), "%zu: back %.0f mm, tilted x %+.0f y %+.0f deg", i,
                    std::abs(place.move.translation().z()) * 1000, axis.x() + 0.0, axis.y() + 0.0);
    else
      std::snprintf(label, sizeof(label), "%zu: back %.0f mm, turned x %+.0f y %+.0f z %+.0f deg", i,
                    std::abs(place.move.translation().z()) * 1000, axis.x() + 0.0, axis.y() + 0.0,
                    axis.z() + 0.0);
    const cv::Scalar colour = place.found ? cv::Scalar(0, 200, 0) : cv::Scalar(80, 80, 255);
    cv::putText(sheet, label, corner + cv::Point(4, kLabel - 6), cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1,
                cv::LINE_AA);
    const cv::Rect area(corner + cv::Point(0, kLabel), tile_size);
    if (!tiles[i].empty() && tiles[i].size() == tile_size && tiles[i].type() == CV_8UC3) {
      tiles[i].copyTo(sheet(area));
    } else {
      cv::putText(sheet, place.reached ? "no picture" : "out of the left arm's reach",
                  area.tl() + cv::Point(8, tile_size.height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
    }
  }
  return sheet;
}

nlohmann::json writeRunOutputs(const std::string& folder, const SessionResult& result, nlohmann::json metrics,
                               const RunContext& context, const std::function<void(nlohmann::json&)>& stamp) {
  const fs::path partial(folder);
  // The pictures there are, with their captions in the report.
  std::vector<std::pair<std::string, std::string>> pictures;
  auto picture = [&](const std::string& file, const cv::Mat& image, const std::string& caption) {
    if (image.empty()) return;
    writePicture(partial / file, image);
    if (!caption.empty()) pictures.emplace_back(file, caption);
  };
  const bool drew = !result.log.empty();
  // The plots first: gnuplot draws them in its own process while the
  // pictures and the log are written here.
  std::string plots_missing;
  pid_t gnuplot_pid = -1;
  if (drew) {
    // The plots need no more points than they have pixels across.
    writeLogCsv((partial / "plot_data.csv").string(), result.log, result.sheet.rMo,
                std::max<size_t>(1, result.log.size() / 1500), plotColumns());
    ForceBand band;
    band.min = metrics["pen_force_band_n"][0].get<double>();
    band.max = metrics["pen_force_band_n"][1].get<double>();
    writeTextFileAtomically((partial / "plots.gp").string(), plotScript(band));
  }
  if (!drew) {
    plots_missing = "nothing was drawn";
  } else if (interruptRequested()) {
    plots_missing = "the run was interrupted";
  } else {
    // An argument vector, never a shell: the folder's name is only data.
    ChildSpec gnuplot;
    gnuplot.argv = {"gnuplot", "plots.gp"};
    gnuplot.working_dir = partial.string();
    gnuplot.stdout_path = (partial / "gnuplot.log").string();
    gnuplot.stderr_path = "=stdout";
    gnuplot_pid = startChild(gnuplot);
    if (gnuplot_pid < 0) plots_missing = "gnuplot was not found (Debian package gnuplot-nox)";
  }
  // Waited for before the report says whether the plots are there, and on
  // any error meanwhile (no child is left behind).
  struct PlotWait {
    pid_t& pid;
    std::string& missing;
    void wait() {
      if (pid < 0) return;
      const ChildExit plotted = waitChild(pid);
      pid = -1;
      if (!plotted.succeeded()) missing = "gnuplot failed (" + plotted.describe() + ", see gnuplot.log)";
    }
    ~PlotWait() { wait(); }
  } plot_wait{gnuplot_pid, plots_missing};
  picture("input.png", onPaper(result.input.ink), "Expected from the input");
  picture("expected.png", onPaper(result.expected.ink), "Expected (the planned strokes)");
  if (drew) picture("planned.png", onPaper(result.planned.ink), "Planned (measured pen tip)");
  picture("drawn.png", onPaper(result.drawn.ink), "Drawn (camera)");
  picture("drawn_front_view.png", result.drawn_front_view, "");
  if (!result.truth.ink.empty()) {
    picture("truth.png", onPaper(result.truth.ink), "Drawn (the twin's true ink)");
    picture(
        "truth_breaks.png",
        breaksPicture(result.truth_expected, result.truth, result.truth_breaks.missing, result.truth_view),
        "True ink along the strokes: missing red, extra blue");
  }
  if (!result.drawn.ink.empty()) {
    picture("breaks.png",
            breaksPicture(result.expected, result.drawn, result.drawn_breaks.missing, result.view),
            "Camera along the strokes: missing red, extra blue");
  }
  if (!result.first_pass_drawn.ink.empty()) {
    picture("completion.png", completionPicture(result),
            "Completion: the camera's drawing before it (black), the stretches drawn again (green, then "
            "orange), still missing (red)");
  }
  picture("camera_before.png", result.camera_before.image, "Camera before");
  picture("camera_after.png", result.camera_after.image, "Camera after");
  // The dots found, or what a failed search found; an estimate without dots
  // (an old recording) has nothing to show.
  const bool dots_found = result.failure != SessionFailure::kSheetNotFound &&
                          std::any_of(result.sheet.dot_pixels.begin(), result.sheet.dot_pixels.end(),
                                      [](const Eigen::Vector2d& p) { return !p.isZero(); });
  if (dots_found || result.failure == SessionFailure::kSheetNotFound) {
    picture("dot_search.png", dotSearchPicture(result.sheet, dots_found),
            dots_found ? "Dot search (the dots found)" : "Dot search (what the search found)");
  }
  if (!result.sheet_search.empty()) {
    picture("sheet_search.png", sheetSearchPicture(result.sheet_search),
            "Sheet search (the places the hand camera looked from)");
  }
  if (!context.strokes_svg.empty())
    writeTextFileAtomically((partial / "strokes.svg").string(), context.strokes_svg);
  writeTextFileAtomically((partial / "scenario.yaml").string(), context.effective_scenario);
  writeLogCsv((partial / "log.csv").string(), result.log, result.sheet.rMo);
  plot_wait.wait();
  if (interruptRequested()) {  // while plotting, say
    metrics["interrupted"] = true;
    metrics["interrupt_signal"] = interruptSignal();
  }
  if (stamp) stamp(metrics);
  writeTextFileAtomically((partial / "report.html").string(),
                          reportHtml(metrics, context, plots_missing, pictures));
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
  // Last, so that its figures (the wall time) cover everything written.
  if (stamp) stamp(metrics);
  writeTextFileAtomically((partial / "metrics.json").string(), metrics.dump(2) + "\n");
  return metrics;
}

}  // namespace baxter
