// baxter-draw as a user runs it, careless or hostile: output paths with
// quotes, names that try to leave their folder, Ctrl-C and SIGTERM in the
// middle of a drawing or a comparison. Runs the built program.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <sys/stat.h>
#include <time.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "io/child_process.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "report/report_html.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

const std::string kProgram = std::string(BAXTER_BIN_DIR) + "/baxter-draw";
const std::string kScenarios = std::string(BAXTER_SOURCE_DIR) + "/scenarios";
const std::string kFixtures = std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/scenarios";

nlohmann::json readMetrics(const fs::path& folder) {
  return nlohmann::json::parse(readTextFile((folder / "metrics.json").string(), "metrics"));
}

// The real-time clock's now, and a file's modification time on it, in s.
double realTimeNow() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9;
}
double modificationTime(const fs::path& file) {
  struct stat status {};
  if (stat(file.c_str(), &status) != 0) return 0.0;
  return static_cast<double>(status.st_mtim.tv_sec) + status.st_mtim.tv_nsec * 1e-9;
}

class CommandsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::path(BAXTER_TEST_OUTPUT_DIR) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  // Runs the program with args, its output into root_/name.log.
  ChildExit run(const std::vector<std::string>& args, const std::string& name) {
    ChildSpec spec;
    spec.argv = {kProgram};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.stdout_path = (root_ / (name + ".log")).string();
    spec.stderr_path = "=stdout";
    return runChild(spec);
  }
  std::string log(const std::string& name) { return readTextFile((root_ / (name + ".log")).string(), "log"); }
  // Starts the program and sends it a signal after it has drawn a while.
  ChildExit interrupt(const std::vector<std::string>& args, int signal_number, double after_s,
                      const std::string& name) {
    ChildSpec spec;
    spec.argv = {kProgram};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.stdout_path = (root_ / (name + ".log")).string();
    spec.stderr_path = "=stdout";
    const pid_t pid = startChild(spec);
    EXPECT_GT(pid, 0);
    // From when it handles the signal (a loaded machine loads slowly).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!handlesSigterm(pid) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::duration<double>(after_s));
    kill(pid, signal_number);
    return waitChild(pid);
  }
  // Whether the process has its stop handlers installed (SigCgt).
  static bool handlesSigterm(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);) {
      if (line.rfind("SigCgt:", 0) == 0)
        return (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1)) & 1;
    }
    return false;
  }
  fs::path root_;
};

TEST_F(CommandsTest, AnOutputPathWithQuotesIsOnlyData) {
  const fs::path out = root_ / "it's; touch pwned; '";
  const ChildExit exit = run(
      {"run", kScenarios + "/thesis/circle_mark_impedance.yaml", "--out", out.string(), "--quiet"}, "quotes");
  EXPECT_TRUE(exit.started);
  EXPECT_EQ(exit.exit_code, 0) << log("quotes");
  EXPECT_TRUE(fs::exists(out / "plot_forces.png")) << "the plots were lost: " << log("quotes");
  EXPECT_FALSE(fs::exists(root_ / "pwned"));
  EXPECT_FALSE(fs::exists("pwned"));
  EXPECT_TRUE(isResultFolder(out.string()));
}

TEST_F(CommandsTest, AFolderOfTheUsersIsRefusedBeforeAnyWork) {
  const fs::path mine = root_ / "my_data";
  fs::create_directories(mine);
  std::ofstream(mine / "results.csv") << "precious";
  const auto start = std::chrono::steady_clock::now();
  const ChildExit exit =
      run({"run", kScenarios + "/default.yaml", "--out", mine.string(), "--quiet"}, "mine");
  EXPECT_EQ(exit.exit_code, 1);
  EXPECT_NE(log("mine").find("is not a result of this program"), std::string::npos) << log("mine");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0)
      << "refused only after the drawing";
  EXPECT_EQ(readTextFile((mine / "results.csv").string(), "data"), "precious");
  EXPECT_FALSE(fs::exists(root_ / "my_data.previous"));
  // A file as the output folder, and '.', are refused too.
  std::ofstream(root_ / "a_file") << "keep";
  EXPECT_EQ(
      run({"run", kScenarios + "/default.yaml", "--out", (root_ / "a_file").string()}, "file").exit_code, 1);
  EXPECT_EQ(readTextFile((root_ / "a_file").string(), "data"), "keep");
  EXPECT_EQ(run({"play", "--out", "."}, "dot").exit_code, 1);
  EXPECT_NE(log("dot").find("folder name of its own"), std::string::npos) << log("dot");
}

TEST_F(CommandsTest, CtrlCStopsADrawingAndKeepsAMarkedFolder) {
  const fs::path out = root_ / "smiley";
  const ChildExit exit = interrupt({"run", kScenarios + "/default.yaml", "--out", out.string(), "--quiet"},
                                   SIGINT, 1.0, "ctrl_c");
  EXPECT_EQ(exit.exit_code, 130) << log("ctrl_c");
  ASSERT_TRUE(isResultFolder(out.string())) << log("ctrl_c");
  EXPECT_NE(readTextFile((out / kResultMarker).string(), "marker").find("interrupted"), std::string::npos);
  const std::string metrics = readTextFile((out / "metrics.json").string(), "metrics");
  EXPECT_NE(metrics.find("\"interrupted\": true"), std::string::npos);
  EXPECT_NE(metrics.find("\"completed\": false"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "log.csv"));
}

// What a failed run's folder must hold: the marker saying it failed, the
// pictures named, report.html with a FAILED heading and the reason, and
// metrics.json with passed false, the failure and its reason.
void expectFailedFolder(const fs::path& out, const std::string& failure, const std::string& reason,
                        const std::vector<std::string>& pictures, const std::string& log) {
  ASSERT_TRUE(fs::is_directory(out)) << "no folder: " << log;
  EXPECT_TRUE(isResultFolder(out.string()));
  EXPECT_NE(readTextFile((out / kResultMarker).string(), "marker").find("failed"), std::string::npos);
  for (const std::string& picture : pictures)
    EXPECT_TRUE(fs::exists(out / picture)) << picture << " is missing";
  EXPECT_FALSE(fs::exists(out / "drawn.png")) << "nothing was drawn";
  EXPECT_FALSE(fs::exists(out / "camera_after.png"));
  const std::string html = readTextFile((out / "report.html").string(), "report");
  EXPECT_NE(html.find("FAILED"), std::string::npos);
  EXPECT_EQ(html.find("PASSED"), std::string::npos);
  EXPECT_NE(html.find(htmlEscape(reason)), std::string::npos) << "the report does not say why";
  for (const std::string& picture : pictures) EXPECT_NE(html.find(picture), std::string::npos) << picture;
  const nlohmann::json m = readMetrics(out);
  EXPECT_EQ(m.value("passed", true), false);
  EXPECT_EQ(m.value("completed", true), false);
  EXPECT_EQ(m.value("failure", std::string()), failure);
  EXPECT_NE(m.value("stop_reason", std::string()).find(reason), std::string::npos) << m.dump(2);
  EXPECT_FALSE(m.contains("bounds_missed")) << "a drawing that never was misses no bound";
  EXPECT_GT(m.value("wall_time_s", 0.0), 0.0);
}

TEST_F(CommandsTest, DotsNotFoundLeaveAFailedFolderWithWhatTheCameraSaw) {
  const fs::path out = root_ / "dark";
  const ChildExit exit =
      run({"run", kFixtures + "/dots_not_visible.yaml", "--out", out.string(), "--quiet"}, "dark");
  EXPECT_EQ(exit.exit_code, 1) << log("dark");
  EXPECT_NE(log("dark").find("baxter-draw: the sheet's four dots were not found"), std::string::npos)
      << log("dark");
  expectFailedFolder(out, "sheet_not_found", "dots were not found",
                     {"camera_before.png", "dot_search.png", "expected.png"}, log("dark"));
  const nlohmann::json m = readMetrics(out);
  EXPECT_TRUE(m["plane_position_error_mm"].is_null()) << "no estimate to compare with the truth";
}

TEST_F(CommandsTest, ADrawingOutOfReachLeavesAFailedFolderWithTheSheetsPictures) {
  const fs::path out = root_ / "unreachable";
  const ChildExit exit =
      run({"run", kFixtures + "/sheet_out_of_reach.yaml", "--out", out.string(), "--quiet"}, "unreachable");
  EXPECT_EQ(exit.exit_code, 1) << log("unreachable");
  EXPECT_NE(log("unreachable").find("baxter-draw: the drawing is out of the right arm's reach"),
            std::string::npos)
      << log("unreachable");
  expectFailedFolder(out, "out_of_reach", "out of the right arm's reach",
                     {"camera_before.png", "dot_search.png", "expected.png"}, log("unreachable"));
  const nlohmann::json m = readMetrics(out);
  EXPECT_TRUE(m["plane_position_error_mm"].is_number()) << "the sheet was found";
}

TEST_F(CommandsTest, APassedRunsWallTimeCoversTheWholeProgramToItsLastFile) {
  const fs::path out = root_ / "mark";
  const double started = realTimeNow();
  const auto outer_start = std::chrono::steady_clock::now();
  const ChildExit exit = run(
      {"run", kScenarios + "/thesis/circle_mark_impedance.yaml", "--out", out.string(), "--quiet"}, "mark");
  const double outer = std::chrono::duration<double>(std::chrono::steady_clock::now() - outer_start).count();
  ASSERT_EQ(exit.exit_code, 0) << log("mark");
  const nlohmann::json m = readMetrics(out);
  const double wall = m.value("wall_time_s", 0.0);
  std::cout << "wall_time_s " << wall << " s, the program took " << outer << " s from outside\n";
  // The process's start time is kept in 10 ms ticks: it may read up to one
  // tick before the outer timer's start.
  EXPECT_LE(wall, outer + 0.011);
  // It reaches the last byte: metrics.json, written last, just after the
  // time is taken. (The process's exit comes after it, and takes long under
  // the sanitizers: the outer time is no lower bound.)
  EXPECT_GE(wall, modificationTime(out / "metrics.json") - started - 0.25)
      << "the wall time leaves out part of the run";
  // It covers the report, and metrics.json is the last file written. The
  // child starts a little after `started` (fork and exec: about 50 ms under
  // the sanitizers on a busy machine), which the wall time does not count.
  EXPECT_GE(wall + 0.25, modificationTime(out / "report.html") - started);
  for (const auto& entry : fs::directory_iterator(out)) {
    if (entry.path().filename() == kResultMarker) continue;  // marked before metrics.json
    EXPECT_LE(modificationTime(entry.path()), modificationTime(out / "metrics.json")) << entry.path();
  }
  EXPECT_TRUE(m["wall_time_breakdown_s"].contains("write_results"));
  EXPECT_TRUE(m["wall_time_breakdown_s"].contains("start"));
  EXPECT_EQ(m.value("passed", false), true);
  EXPECT_FALSE(m.contains("failure"));
  EXPECT_NE(readTextFile((out / "report.html").string(), "report").find("PASSED"), std::string::npos);
  EXPECT_NE(readTextFile((out / kResultMarker).string(), "marker").find("complete"), std::string::npos);
}

// A scenario whose name tries to leave the comparison's folder and to get
// into its HTML.
void writeHostileScenario(const fs::path& path) {
  std::ofstream(path) << "name: \"../../escaped <b>bold</b>\"\n"
                         "input: {kind: shape, shape: circle_mark, diameter_mm: 30}\n"
                         "controller: {type: impedance}\n";
}

TEST_F(CommandsTest, CompareKeepsNamesInsideItsFolderAndOutOfItsHtml) {
  const fs::path scenario = root_ / "hostile.yaml";
  writeHostileScenario(scenario);
  const fs::path out = root_ / "compare";
  const ChildExit exit =
      run({"compare", scenario.string(), "--runs", "1", "--jobs", "1", "--out", out.string()}, "compare");
  EXPECT_EQ(exit.exit_code, 0) << log("compare");
  EXPECT_FALSE(fs::exists(root_.parent_path() / "escaped <b>bold<"));
  for (const auto& entry : fs::recursive_directory_iterator(root_.parent_path().parent_path())) {
    EXPECT_EQ(entry.path().string().find("escaped <b>"), std::string::npos) << entry.path();
  }
  // Runs are kept by their index, never by their name.
  EXPECT_TRUE(fs::exists(out / "runs" / "000000" / "out" / "drawn.png"));
  EXPECT_TRUE(fs::exists(out / "results.sqlite"));
  const std::string sweep_html = readTextFile((out / "sweep.html").string(), "html");
  EXPECT_EQ(sweep_html.find("<b>bold"), std::string::npos);
  const std::string html = readTextFile((out / "compare.html").string(), "html");
  EXPECT_EQ(html.find("<b>bold"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;bold"), std::string::npos);
  EXPECT_TRUE(isResultFolder(out.string()));
}

TEST_F(CommandsTest, SigtermStopsCompareAndItsRuns) {
  const fs::path out = root_ / "compare";
  const ChildExit exit = interrupt(
      {"compare", kScenarios + "/default.yaml", "--runs", "4", "--jobs", "2", "--out", out.string()}, SIGTERM,
      2.5, "sigterm");
  EXPECT_EQ(exit.exit_code, 143) << log("sigterm");
  ASSERT_TRUE(isResultFolder(out.string())) << log("sigterm");
  EXPECT_NE(readTextFile((out / kResultMarker).string(), "marker").find("interrupted"), std::string::npos);
  // No run is left behind: nothing still writes under the folder.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::ifstream cmdline(entry.path() / "cmdline");
    std::string text((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find(out.string() + ".partial"), std::string::npos) << "an orphaned run: " << entry.path();
  }
  // The runs that were under way say they were interrupted.
  const std::string md = readTextFile((out / "compare.md").string(), "table");
  EXPECT_NE(md.find("interrupted"), std::string::npos) << md;
}

// Calibrating the rig (the hand camera 10 mm and 2 degrees off its mount,
// the pen 5 mm off): calibrate writes a file, a run with it lands the
// circle in place where one without misses its bounds, run --calibrate
// does both in one run and keeps the calibration's files in its folder;
// a bad file and both options together are refused before any work.
TEST_F(CommandsTest, ACalibrationFileOrACalibrationFirstLandsTheDrawingInPlace) {
  const std::string scenario = kFixtures + "/calibration_mount_and_pen.yaml";
  const fs::path calibrated = root_ / "calibration";
  ASSERT_EQ(run({"calibrate", scenario, "--out", calibrated.string(), "--quiet"}, "calibrate").exit_code, 0)
      << log("calibrate");
  EXPECT_NE(log("calibrate").find("calibration.yaml: the hand camera"), std::string::npos)
      << log("calibrate");
  for (const char* file :
       {"calibration.yaml", "calibration.json", "calibration_marks.png", "calibration_views.png"})
    EXPECT_TRUE(fs::exists(calibrated / file)) << file;
  EXPECT_TRUE(isResultFolder(calibrated.string()));
  const nlohmann::json figures =
      nlohmann::json::parse(readTextFile((calibrated / "calibration.json").string(), "json"));
  EXPECT_EQ(figures["calibrated"], true);
  EXPECT_LT(figures["calibration_pen_tip_error_across_mm"].get<double>(), 1.5);

  const fs::path with = root_ / "with";
  EXPECT_EQ(run({"run", scenario, "--out", with.string(), "--quiet", "--calibration",
                 (calibrated / "calibration.yaml").string()},
                "with")
                .exit_code,
            0)
      << log("with");
  EXPECT_EQ(readMetrics(with)["calibration_applied"], true);
  EXPECT_LT(readMetrics(with)["truth_drawing_offset_mm"].get<double>(), 1.5);
  const fs::path without = root_ / "without";
  EXPECT_EQ(run({"run", scenario, "--out", without.string(), "--quiet"}, "without").exit_code, 2)
      << log("without");
  EXPECT_GT(readMetrics(without)["truth_drawing_offset_mm"].get<double>(), 10.0);

  const fs::path first = root_ / "first";
  EXPECT_EQ(run({"run", scenario, "--out", first.string(), "--quiet", "--calibrate"}, "first").exit_code, 0)
      << log("first");
  for (const char* file : {"calibration.yaml", "calibration_marks.png", "drawn.png"})
    EXPECT_TRUE(fs::exists(first / file)) << file;
  const nlohmann::json m = readMetrics(first);
  EXPECT_LT(m["truth_drawing_offset_mm"].get<double>(), 1.5);
  // The marks are on the sheet, blanked where the drawing is judged.
  EXPECT_LT(m["truth_spurious_ink"].get<double>(), 0.01);
  for (const auto& entry : fs::directory_iterator(root_))
    EXPECT_EQ(entry.path().filename().string().find(".calibration-"), std::string::npos) << entry.path();

  std::ofstream(root_ / "bad.yaml") << "hand_camera_xyz_mm: [1, 2]\n";
  EXPECT_EQ(run({"run", scenario, "--out", (root_ / "bad").string(), "--calibration",
                 (root_ / "bad.yaml").string()},
                "bad")
                .exit_code,
            1);
  EXPECT_NE(log("bad").find("bad.yaml:1: hand_camera_xyz_mm"), std::string::npos) << log("bad");
  EXPECT_FALSE(fs::exists(root_ / "bad"));
  EXPECT_EQ(run({"run", scenario, "--calibrate", "--calibration", (calibrated / "calibration.yaml").string()},
                "both")
                .exit_code,
            1);
  EXPECT_NE(log("both").find("excludes"), std::string::npos) << log("both");
}

}  // namespace
}  // namespace baxter
