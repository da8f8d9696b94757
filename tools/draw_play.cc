#include "draw_play.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include <unistd.h>
#include <algorithm>

#include "backends.h"
#include "control/controller_factory.h"
#include "game/game_session.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "model/joint_poses.h"
#include "report/drawing_report.h"

namespace baxter {

namespace fs = std::filesystem;

namespace {

Mark markFromName(const std::string& name) {
  if (name == "x") return Mark::kCross;
  if (name == "o") return Mark::kCircle;
  throw std::runtime_error("--mark " + name + ": give x or o");
}

std::string fixed(double value, int precision) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", precision, value);
  return text;
}

void writePicture(const fs::path& path, const cv::Mat& image) {
  if (image.empty()) return;
  if (!cv::imwrite(path.string(), image))
    throw std::runtime_error(path.string() + ": cannot write the picture");
}

std::string pictureName(const GameMove& move) {
  char name[64];
  std::snprintf(name, sizeof name, "move_%02d_%s.png", move.number, playerName(move.player));
  return name;
}

// The one-page report: the result, the pictures, the moves and the drawings' metrics.
std::string reportHtml(const GameResult& game, const nlohmann::json& summary, const nlohmann::json& metrics) {
  std::ostringstream h;
  const std::string winner = game.winner == "draw"    ? "A draw"
                             : game.winner == "robot" ? "The robot wins"
                                                      : "The person wins";
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>Tic-tac-toe: " << winner << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}img{max-width:100%;border:1px solid "
       "#ccc}"
       "table{border-collapse:collapse;margin-bottom:1em}td,th{border:1px solid #ccc;padding:3px "
       "8px;text-align:left}"
       ".grid{display:grid;grid-template-columns:repeat(3,1fr);gap:1em}figure{margin:0}pre{font-size:1.4em}</"
       "style>"
       "</head><body>\n";
  h << "<h1>Tic-tac-toe: " << winner << "</h1>\n<p>The person plays " << markName(game.person_mark)
    << ", the robot " << markName(game.robot_mark) << "; the " << playerName(game.first)
    << " started. Opponent " << htmlEscape(summary.value("opponent", std::string())) << ", backend "
    << htmlEscape(summary.value("backend", std::string())) << ", seed " << summary.value("seed", 0) << ". "
    << game.moves.size() << " moves, " << fixed(summary.value("robot_time_s", 0.0), 0) << " s robot time in "
    << fixed(summary.value("wall_time_s", 0.0), 1)
    << " s. Cells are numbered 1 (top-left) to 9 (bottom-right) as seen in the front view.</p>\n";
  h << "<pre>" << htmlEscape(game.board.text()) << "</pre>\n";
  h << "<h2>Moves</h2>\n<table><tr><th>move</th><th>player</th><th>mark</th><th>cell</th><th>how</th>"
       "<th>coverage</th><th>chamfer mm</th><th>spurious ink</th></tr>\n";
  size_t drawing = 1;
  for (const GameMove& move : game.moves) {
    h << "<tr><td>" << move.number << "</td><td>" << playerName(move.player) << "</td><td>"
      << markName(move.mark) << "</td><td>" << move.cell + 1 << "</td><td>";
    if (move.player == Player::kRobot) {
      const nlohmann::json& m = metrics["marks"][drawing - 1];
      h << "minimax " << move.minimax_value << "</td><td>" << fixed(m.value("coverage", 0.0), 2)
        << "</td><td>" << fixed(m.value("chamfer_mm", 0.0), 2) << "</td><td>"
        << fixed(m.value("spurious_ink", 0.0), 3) << "</td></tr>\n";
      ++drawing;
    } else {
      h << "seen at attempt " << move.attempts << ", outline " << fixed(move.detection.contour_area_px, 0)
        << " px</td><td></td><td></td><td></td></tr>\n";
    }
  }
  h << "</table>\n<p>Result: <b>" << htmlEscape(game.winner) << "</b>.</p>\n";
  h << "<h2>The sheet after every move (front view)</h2>\n<div class='grid'>\n";
  h << "<figure><img src='board.png'><figcaption>The board</figcaption></figure>\n";
  for (const GameMove& move : game.moves) {
    const std::string picture = pictureName(move);
    h << "<figure><img src='" << picture << "'><figcaption>Move " << move.number << ": "
      << playerName(move.player) << " " << markName(move.mark) << " in cell " << move.cell + 1;
    if (move.player == Player::kPerson) {
      h << " (<a href='" << picture.substr(0, picture.size() - 4) << "_detection.png'>detection</a>)";
    }
    h << "</figcaption></figure>\n";
  }
  h << "</div>\n<h2>Drawings</h2>\n<table><tr><th>drawing</th><th>coverage</th><th>chamfer mm</th>"
       "<th>p95 mm</th><th>spurious ink</th><th>match</th><th>force in band</th><th>drawing time s</th>"
       "<th>sheet error mm</th></tr>\n";
  auto row = [&](const std::string& name, const nlohmann::json& m) {
    h << "<tr><td>" << htmlEscape(name) << "</td><td>" << fixed(m.value("coverage", 0.0), 3) << "</td><td>"
      << fixed(m.value("chamfer_mm", 0.0), 2) << "</td><td>" << fixed(m.value("p95_distance_mm", 0.0), 2)
      << "</td><td>" << fixed(m.value("spurious_ink", 0.0), 3) << "</td><td>"
      << fixed(m.value("match_expected_drawn", 0.0), 4) << "</td><td>"
      << fixed(m.value("pen_force_in_band_fraction", 0.0), 2) << "</td><td>"
      << fixed(m.value("drawing_time_s", 0.0), 1) << "</td><td>"
      << (m.contains("plane_position_error_mm") ? fixed(m["plane_position_error_mm"].get<double>(), 2) : "")
      << "</td></tr>\n";
  };
  row("board", metrics["board"]);
  for (const nlohmann::json& m : metrics["marks"]) row(m.value("name", std::string()), m);
  h << "</table>\n<p>Files: <a href='game.json'>game.json</a>, <a href='metrics.json'>metrics.json</a>. "
       "The marks' metrics count only the ink each drawing added.</p>\n</body></html>\n";
  return h.str();
}

}  // namespace

PlayOutcome playGame(const PlayOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Mark person_mark = markFromName(options.mark);
  if (!options.first.empty() && options.first != "robot" && options.first != "person") {
    throw std::runtime_error("--first " + options.first + ": give robot or person");
  }
  std::unique_ptr<MoveChooser> chooser =
      makeMoveChooser(options.opponent, options.seed);            // checked before any motion
  const std::string target = checkResultTarget(options.out_dir);  // before any motion
  {
    const std::vector<std::string> built = builtBackends();
    if (options.backend == "ros" && std::count(built.begin(), built.end(), "ros") && !isatty(fileno(stdin))) {
      // A game on the robot needs the person at a terminal: to confirm the
      // motion, to say who starts, and to tell when a move is made.
      throw std::runtime_error(
          "--backend ros: a game on the robot needs the person at a terminal (stdin is not one)");
    }
    TwinConfig twin_config;
    twin_config.seed = options.seed;
    BackendOptions backend_options;
    backend_options.twin = twin_config;
    backend_options.control_period = twin_config.control_period;
    backend_options.motion_plan = "draw the board and its marks with the right arm";
    backend_options.quiet = options.quiet;
    std::unique_ptr<OpenedBackend> backend = openBackend(options.backend, backend_options);
    const RobotModel& model = backend->model();
    const JointPoses& poses = backend->poses();

    const GameSetup setup =
        defaultGameSetup(twin_config.scene, poses.get(twin_config.initial_pose), twin_config.control_period);
    std::unique_ptr<DrawingController> controller =
        makeController(setup.controller, model.armChain("base", "right_pen_tip"));
    GameConfig config = setup.game;
    config.person_mark = person_mark;

    const std::string chooser_name = chooser->name();
    std::unique_ptr<Opponent> opponent =
        backend->simulatedPerson(config.board, std::move(chooser), options.seed * 7919 + 3);
    std::string opponent_name;
    if (opponent) {
      opponent_name = chooser_name;
      config.first = options.first == "robot" ? Player::kRobot : Player::kPerson;
    } else {
      if (options.opponent_given)
        std::cerr << "note: --opponent is for the simulated person; a person plays here\n";
      opponent_name = "person at the terminal";
      auto terminal = std::make_unique<TerminalOpponent>(std::cin, std::cout);
      config.first = options.first.empty()      ? terminal->askWhoStarts()
                     : options.first == "robot" ? Player::kRobot
                                                : Player::kPerson;
      opponent = std::move(terminal);
    }

    GameSession session(backend->robot(), model, config, *controller, backend->truth());
    const GameResult game = session.play(*opponent, [&](const std::string& line) {
      if (!options.quiet) std::cerr << "  " << line << "\n";
    });

    PlayOutcome outcome;
    const std::map<std::string, std::string> versions = libraryVersions();
    auto drawingJson = [&](const GameDrawing& d) {
      RunContext context;
      context.have_truth = d.have_truth;
      context.true_rMo = d.true_rMo;
      context.wall_time_s = d.wall_time_s;
      context.pen_force_band = config.session.pen_force_band;
      context.pen_force_limit = setup.controller.safety.pen_force_limit;
      nlohmann::json m = drawingMetrics(d.result, context);
      m.erase("versions");
      m["name"] = d.name;
      return m;
    };
    outcome.metrics["board"] = drawingJson(game.drawings.front());
    outcome.metrics["marks"] = nlohmann::json::array();
    for (size_t i = 1; i < game.drawings.size(); ++i) {
      nlohmann::json m = drawingJson(game.drawings[i]);
      m["move"] = game.drawings[i].move;
      outcome.metrics["marks"].push_back(m);
    }
    outcome.metrics["versions"] = versions;

    nlohmann::json& g = outcome.game;
    g["winner"] = game.winner;
    g["first"] = playerName(game.first);
    g["person_mark"] = markName(game.person_mark);
    g["robot_mark"] = markName(game.robot_mark);
    g["opponent"] = opponent_name;
    g["backend"] = options.backend;
    g["seed"] = options.seed;
    g["moves"] = nlohmann::json::array();
    for (const GameMove& move : game.moves) {
      nlohmann::json m;
      m["number"] = move.number;
      m["player"] = playerName(move.player);
      m["mark"] = markName(move.mark);
      m["cell"] = move.cell + 1;
      m["robot_time_s"] = move.robot_time_s;
      m["picture"] = pictureName(move);
      if (move.player == Player::kRobot) {
        m["minimax_value"] = move.minimax_value;
      } else {
        m["attempts"] = move.attempts;
        m["outline_px"] = move.detection.contour_area_px;
        m["centroid_mm"] = {move.detection.centroid_sheet.x() * 1000,
                            move.detection.centroid_sheet.y() * 1000};
      }
      g["moves"].push_back(m);
    }
    std::vector<std::string> rows;
    std::stringstream text(game.board.text());
    for (std::string line; std::getline(text, line);) rows.push_back(line);
    g["final_board"] = rows;
    g["board_coverage"] = outcome.metrics["board"]["coverage"];
    g["robot_time_s"] = backend->robot().time();
    outcome.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    g["wall_time_s"] = outcome.wall_time_s;

    ResultFolder folder(target);
    const fs::path partial(folder.path());
    writePicture(partial / "board.png", game.board_front_view);
    for (const GameMove& move : game.moves) {
      writePicture(partial / pictureName(move), move.front_view);
      if (move.player == Player::kPerson) {
        const std::string name = pictureName(move);
        writePicture(partial / (name.substr(0, name.size() - 4) + "_detection.png"),
                     detectionPicture(move.front_view, move.detection));
      }
    }
    writeTextFileAtomically((partial / "game.json").string(), g.dump(2) + "\n");
    writeTextFileAtomically((partial / "metrics.json").string(), outcome.metrics.dump(2) + "\n");
    writeTextFileAtomically((partial / "report.html").string(), reportHtml(game, g, outcome.metrics));
    folder.finish();
    return outcome;
  }
}

}  // namespace baxter
